// Picking contact lists by step, as boats and physics do in lock-step.
#include <catch2/catch.hpp>

#include <string>

#include "common/msgs/contact_lists_by_step.hpp"

namespace vfleet::msgs {
namespace {

ContactList List(const std::string& source, std::uint64_t step) {
  ContactList list;
  list.source_id = source;
  list.step = step;
  Contact c;
  c.contact_id = source + "-" + std::to_string(step);
  list.contacts.push_back(c);
  return list;
}

std::string IdsAt(const ContactListsByStep& lists, std::uint64_t step) {
  std::string out;
  for (const ContactList* list : lists.At(step)) out += (out.empty() ? "" : " ") + list->contacts.front().contact_id;
  return out;
}

TEST_CASE("each source's list of the step is picked, not the one that arrived last", "[msgs][contacts]") {
  ContactListsByStep lists;
  lists.Add(List("ais", 5));
  lists.Add(List("ais", 6));  // a step ahead
  lists.Add(List("obst", 5));
  CHECK(IdsAt(lists, 5) == "ais-5 obst-5");
  CHECK(IdsAt(lists, 6) == "ais-6 obst-5");  // obst has nothing for 6 yet: its latest before
  CHECK(IdsAt(lists, 4).empty());            // nobody has a list that old
}

TEST_CASE("a step is complete when every source heard of has its list", "[msgs][contacts]") {
  ContactListsByStep lists;
  CHECK(lists.LiveSourcesHave(3));         // no source: nothing to wait for
  CHECK_FALSE(lists.LiveSourcesReached(3));  // ... but physics waits until one is heard of
  lists.Add(List("ais", 3));
  lists.Add(List("obst", 2));
  CHECK_FALSE(lists.LiveSourcesHave(3));
  CHECK_FALSE(lists.LiveSourcesReached(3));
  lists.Add(List("obst", 4));
  CHECK_FALSE(lists.LiveSourcesHave(3));  // obst skipped 3
  CHECK(lists.LiveSourcesReached(3));
  CHECK_FALSE(lists.LiveSourcesHave(4));
}

TEST_CASE("a source more than a step behind has fallen silent: it is not waited for until it catches up",
          "[msgs][contacts]") {
  ContactListsByStep lists;
  lists.Add(List("ais", 10));
  lists.Add(List("obst", 10));
  CHECK(lists.LiveSourcesHave(10));
  CHECK_FALSE(lists.LiveSourcesHave(11));   // both a step behind: still waited for
  lists.Add(List("obst", 11));
  lists.Add(List("obst", 12));
  CHECK(lists.LiveSourcesHave(12));          // ais, two steps behind, is not
  CHECK(lists.LiveSourcesReached(12));
  CHECK(IdsAt(lists, 12) == "ais-10 obst-12");  // its last list is still there
  lists.Add(List("ais", 13));
  lists.Add(List("obst", 13));
  CHECK(lists.LiveSourcesHave(13));
  CHECK_FALSE(lists.LiveSourcesHave(14));   // caught up: waited for again
}

TEST_CASE("the sources physics names are waited for, even by a process that has not heard of them yet",
          "[msgs][contacts]") {
  ContactListsByStep physics;
  physics.Add(List("ais", 21));
  physics.Add(List("obst", 20));
  physics.Add(List("old", 12));  // fallen silent: not named
  const std::vector<ContactSourceStep> named = physics.LiveSources(20);
  REQUIRE(named.size() == 2);
  CHECK((named[0].source_id == "ais" && named[0].step == 21));
  CHECK((named[1].source_id == "obst" && named[1].step == 20));

  ContactListsByStep boat;  // restarted: has discovered nobody yet
  CHECK(boat.LiveSourcesHave(20));     // what it would go by alone: nothing to wait for
  CHECK_FALSE(boat.Have(named, 20));   // what physics named: ais and obst
  boat.Add(List("ais", 20));
  CHECK_FALSE(boat.Have(named, 20));
  boat.Add(List("obst", 19));
  CHECK_FALSE(boat.Have(named, 20));   // obst's list of 20 is the one physics had
  boat.Add(List("obst", 20));
  CHECK(boat.Have(named, 20));
  CHECK(boat.Have(named, 19));         // an earlier step: those lists or later ones are in

  ContactListsByStep skipped;          // a source with no list of the step, but a later one
  skipped.Add(List("ais", 22));
  skipped.Add(List("obst", 21));
  CHECK(skipped.Have(named, 20));
  ContactList half = List("ais", 20);  // ... but some pages of the step: the rest are awaited
  half.pages = 2;
  ContactListsByStep paged;
  paged.Add(half);
  paged.Add(List("ais", 21));
  paged.Add(List("obst", 20));
  CHECK_FALSE(paged.Have(named, 20));
}

TEST_CASE("a step's list in pages counts once all its pages are in, in page order", "[msgs][contacts]") {
  ContactListsByStep lists;
  ContactList last = List("ais", 7);
  last.page = 2;
  last.pages = 3;
  last.contacts.front().contact_id = "c";
  ContactList first = List("ais", 7);
  first.pages = 3;
  first.contacts.front().contact_id = "a";
  ContactList middle = first;
  middle.page = 1;
  middle.contacts.front().contact_id = "b";
  middle.overflow = 5;
  lists.Add(last);
  lists.Add(first);
  CHECK_FALSE(lists.LiveSourcesHave(7));
  CHECK(lists.At(7).empty());
  lists.Add(first);  // a page heard twice counts once
  lists.Add(middle);
  REQUIRE(lists.LiveSourcesHave(7));
  const auto at = lists.At(7);
  REQUIRE(at.size() == 1);
  REQUIRE(at.front()->contacts.size() == 3);
  CHECK(at.front()->contacts[0].contact_id == "a");
  CHECK(at.front()->contacts[1].contact_id == "b");
  CHECK(at.front()->contacts[2].contact_id == "c");
  CHECK(at.front()->overflow == 5);
}

TEST_CASE("only the newest lists of each source are kept", "[msgs][contacts]") {
  ContactListsByStep lists;
  for (std::uint64_t step = 1; step <= 10; ++step) lists.Add(List("ais", step));
  CHECK(IdsAt(lists, 10) == "ais-10");
  CHECK(IdsAt(lists, 7) == "ais-7");
  CHECK(IdsAt(lists, 6).empty());  // steps 1..6 are gone: 4 kept
  lists.Add(List("ais", 8));       // a repeat does not add
  CHECK(IdsAt(lists, 8) == "ais-8");
  CHECK(IdsAt(lists, 7) == "ais-7");
}

}  // namespace
}  // namespace vfleet::msgs
