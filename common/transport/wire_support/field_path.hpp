#pragma once
// Where a value sits inside a message ("Mission.phases[2].transitions[0].polygon"). Conversions
// run for every sample, so a path is a chain of stack frames that is only formatted into a string
// when something is wrong with the value. A path points to its parent: build child paths inside
// the expression that uses them (or as named locals), never keep one beyond its parent's scope.

#include <cstddef>
#include <string>

namespace vfleet::transport {

class FieldPath {
 public:
  explicit FieldPath(const char* root) : parent_(nullptr), name_(root) {}

  FieldPath Field(const char* name) const { return FieldPath(this, name, kNoIndex); }
  FieldPath Item(std::size_t index) const { return FieldPath(this, nullptr, index); }

  std::string ToString() const;

 private:
  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);
  FieldPath(const FieldPath* parent, const char* name, std::size_t index)
      : parent_(parent), name_(name), index_(index) {}

  const FieldPath* parent_;
  const char* name_;  // nullptr for an item of a sequence
  std::size_t index_ = kNoIndex;
};

}  // namespace vfleet::transport
