#pragma once
// Result<T>: either a value or the list of everything that was wrong with the input.
// Used for untrusted data (files, wire messages, NMEA); programmer errors throw instead.

#include <cassert>
#include <stdexcept>
#include <utility>
#include <variant>

#include "common/core/error.hpp"

namespace vfleet {

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Errors errors) : state_(std::move(errors)) {  // NOLINT(google-explicit-constructor)
    if (std::get<Errors>(state_).empty()) throw std::logic_error("Result: failure without an error");
  }
  Result(Error error) : Result(Errors{std::move(error)}) {}  // NOLINT(google-explicit-constructor)

  bool ok() const noexcept { return std::holds_alternative<T>(state_); }
  explicit operator bool() const noexcept { return ok(); }

  const T& value() const& { return Checked(); }
  T& value() & { return Checked(); }
  T&& value() && { return std::move(Checked()); }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  const Errors& errors() const {
    if (ok()) throw std::logic_error("Result: errors() on a success");
    return std::get<Errors>(state_);
  }

 private:
  T& Checked() {
    if (!ok()) throw std::logic_error("Result: value() on a failure: " + ToString(errors()));
    return std::get<T>(state_);
  }
  const T& Checked() const { return const_cast<Result*>(this)->Checked(); }

  std::variant<T, Errors> state_;
};

}  // namespace vfleet
