#pragma once
// The contact lists of every source, by step. Broadcasters publish a step ahead, so a lock-step
// participant (a boat answering a step, physics simulating it) picks each source's list of that
// very step by its number, or the latest one before it: the list that arrived last is not always
// the right one, and picking by number is what makes lock-step runs repeat exactly.
//
// A source's list of a step may come in several pages (more contacts than one sample carries):
// a step counts only once all its pages are in, and then holds them in page order. A page heard
// twice (a transient-local replay after a restart) counts once.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/msgs/messages.hpp"

namespace vfleet::msgs {

class ContactListsByStep {
 public:
  // Keeps the newest kKeptSteps steps of each source: a step ahead and a few behind.
  static constexpr std::size_t kKeptSteps = 4;

  void Add(ContactList page) {
    auto& steps = by_source_[page.source_id];
    Step& step = steps[page.step];
    if (step.pages.empty()) step.expected = std::max<std::uint16_t>(page.pages, 1);
    if (page.page < step.expected && step.pages.count(page.page) == 0) {
      const std::uint16_t index = page.page;
      step.pages.emplace(index, std::move(page));
      if (step.pages.size() == step.expected) Merge(step);
    }
    while (steps.size() > kKeptSteps) steps.erase(steps.begin());
  }

  // Each source's whole list of `step`, or its latest before that step; sources with none are
  // left out.
  std::vector<const ContactList*> At(std::uint64_t step) const {
    std::vector<const ContactList*> out;
    for (const auto& [source, steps] : by_source_) {
      if (const ContactList* l = LatestUpTo(steps, step)) out.push_back(l);
    }
    return out;
  }

  // No page of any source has come yet.
  bool empty() const noexcept { return by_source_.empty(); }

  // The newest whole list of each source, whatever its step (how stale each source is).
  std::vector<const ContactList*> Newest() const { return At(UINT64_MAX); }

  // What a boat (LiveSourcesHave: every source's whole list of `step` is in) and physics
  // (LiveSourcesReached: every source has a whole list of `step` or a later one) wait for. Only
  // the sources that keep up count: one whose newest whole list is more than a step behind
  // `step` has fallen silent (its process died, its feed stopped) and is not waited for, so a
  // dead broadcaster costs one wait, not one per step; it counts again once it catches up. With
  // no source heard of at all, LiveSourcesReached is false: the first list is waited for.
  bool LiveSourcesHave(std::uint64_t step) const {
    for (const auto& [source, steps] : by_source_) {
      if (Lagging(steps, step)) continue;
      auto it = steps.find(step);
      if (it == steps.end() || !it->second.complete()) return false;
    }
    return true;
  }
  bool LiveSourcesReached(std::uint64_t step) const {
    for (const auto& [source, steps] : by_source_) {
      if (Lagging(steps, step)) continue;
      const ContactList* newest = LatestUpTo(steps, UINT64_MAX);
      if (newest == nullptr || newest->step < step) return false;
    }
    return !by_source_.empty();
  }

  // The sources that keep up at `step`, each with the step of its newest whole list: what
  // physics names in a FleetState, so that a boat waits for those sources even before it has
  // heard of them.
  std::vector<ContactSourceStep> LiveSources(std::uint64_t step) const {
    std::vector<ContactSourceStep> out;
    for (const auto& [source, steps] : by_source_) {
      if (Lagging(steps, step)) continue;
      if (const ContactList* newest = LatestUpTo(steps, UINT64_MAX)) out.push_back({source, newest->step});
    }
    return out;
  }

  // Every named source's whole list of `step` is in (of the source's named step, where that is
  // earlier: physics had no later one). A source that skipped that step counts once a later
  // whole list is in; one with some pages of it, once the rest are.
  bool Have(const std::vector<ContactSourceStep>& sources, std::uint64_t step) const {
    for (const auto& named : sources) {
      const auto it = by_source_.find(named.source_id);
      if (it == by_source_.end()) return false;
      const std::uint64_t wanted = std::min(named.step, step);
      auto at = it->second.lower_bound(wanted);
      if (at != it->second.end() && at->first == wanted) {
        if (!at->second.complete()) return false;
        continue;
      }
      bool later = false;
      for (; at != it->second.end() && !later; ++at) later = at->second.complete();
      if (!later) return false;
    }
    return true;
  }

 private:
  struct Step {
    std::uint16_t expected = 1;
    std::map<std::uint16_t, ContactList> pages;
    ContactList merged;  // once complete
    bool complete() const { return pages.size() == expected; }
  };

  // The pages' contacts move into the merged list (a thousand contacts are not copied twice a
  // step); the pages stay, emptied, to count them and to tell a page heard twice.
  static void Merge(Step& step) {
    ContactList& first = step.pages.begin()->second;
    std::vector<Contact> contacts = std::move(first.contacts);
    first.contacts.clear();
    step.merged = first;
    step.merged.contacts = std::move(contacts);
    for (auto& [index, page] : step.pages) {
      if (&page == &first) continue;
      std::move(page.contacts.begin(), page.contacts.end(), std::back_inserter(step.merged.contacts));
      page.contacts.clear();
      step.merged.overflow = std::max(step.merged.overflow, page.overflow);
    }
    step.merged.page = 0;
    step.merged.pages = step.expected;
  }

  // Nothing heard of the source (not even a page) for a step after `step - 2`.
  static bool Lagging(const std::map<std::uint64_t, Step>& steps, std::uint64_t step) {
    return steps.empty() || steps.rbegin()->first + 1 < step;
  }

  static const ContactList* LatestUpTo(const std::map<std::uint64_t, Step>& steps, std::uint64_t step) {
    for (auto it = steps.upper_bound(step); it != steps.begin();) {
      --it;
      if (it->second.complete()) return &it->second.merged;
    }
    return nullptr;
  }

  std::map<std::string, std::map<std::uint64_t, Step>> by_source_;
};

}  // namespace vfleet::msgs
