#pragma once
// The contact lists of every source, by step. Broadcasters publish a step ahead, so a lock-step
// participant (a boat answering a step, physics simulating it) picks each source's list of that
// very step by its number, or the latest one before it: the list that arrived last is not always
// the right one, and picking by number is what makes lock-step runs repeat exactly.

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
  // Keeps the newest kKeptSteps lists of each source: a step ahead and a few behind.
  static constexpr std::size_t kKeptSteps = 4;

  void Add(ContactList list) {
    auto& lists = by_source_[list.source_id];
    const std::uint64_t step = list.step;
    lists[step] = std::move(list);
    while (lists.size() > kKeptSteps) lists.erase(lists.begin());
  }

  // True if no source was heard of, or every one has published its list of `step`.
  bool EveryoneHas(std::uint64_t step) const {
    for (const auto& [source, lists] : by_source_) {
      if (lists.count(step) == 0) return false;
    }
    return true;
  }

  // True if some source was heard of and every one has published `step` or a later one.
  bool EveryoneReached(std::uint64_t step) const {
    for (const auto& [source, lists] : by_source_) {
      if (lists.empty() || lists.rbegin()->first < step) return false;
    }
    return !by_source_.empty();
  }

  // Each source's list of `step`, or its latest before that step; sources with none are left out.
  std::vector<const ContactList*> At(std::uint64_t step) const {
    std::vector<const ContactList*> out;
    for (const auto& [source, lists] : by_source_) {
      const auto after = lists.upper_bound(step);
      if (after != lists.begin()) out.push_back(&std::prev(after)->second);
    }
    return out;
  }

 private:
  std::map<std::string, std::map<std::uint64_t, ContactList>> by_source_;
};

}  // namespace vfleet::msgs
