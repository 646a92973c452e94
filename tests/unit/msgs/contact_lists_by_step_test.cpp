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
  CHECK(lists.EveryoneHas(3));         // no source: nothing to wait for
  CHECK_FALSE(lists.EveryoneReached(3));  // ... but physics waits until one is heard of
  lists.Add(List("ais", 3));
  lists.Add(List("obst", 2));
  CHECK_FALSE(lists.EveryoneHas(3));
  CHECK_FALSE(lists.EveryoneReached(3));
  lists.Add(List("obst", 4));
  CHECK_FALSE(lists.EveryoneHas(3));  // obst skipped 3
  CHECK(lists.EveryoneReached(3));
  CHECK_FALSE(lists.EveryoneHas(4));
}

TEST_CASE("only the newest lists of each source are kept", "[msgs][contacts]") {
  ContactListsByStep lists;
  for (std::uint64_t step = 1; step <= 10; ++step) lists.Add(List("ais", step));
  CHECK(IdsAt(lists, 10) == "ais-10");
  CHECK(IdsAt(lists, 7) == "ais-7");
  CHECK(IdsAt(lists, 6).empty());  // steps 1..6 are gone: 4 kept
  lists.Add(List("ais", 8));       // a repeat replaces, it does not add
  CHECK(IdsAt(lists, 8) == "ais-8");
  CHECK(IdsAt(lists, 7) == "ais-7");
}

}  // namespace
}  // namespace vfleet::msgs
