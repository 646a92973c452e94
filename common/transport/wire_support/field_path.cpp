#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport {

std::string FieldPath::ToString() const {
  std::string out = parent_ != nullptr ? parent_->ToString() : std::string();
  if (name_ != nullptr) {
    if (!out.empty()) out += '.';
    out += name_;
  } else {
    out += '[' + std::to_string(index_) + ']';
  }
  return out;
}

}  // namespace vfleet::transport
