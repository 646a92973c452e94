#pragma once
// The memory behind an outgoing wire sample. idlc's C types point to their sequence buffers; a
// converter allocates them here, and the arena lives until dds_write has serialized the sample.

#include <cstddef>
#include <memory>
#include <vector>

namespace vfleet::transport::cyclonedds {

class WireArena {
 public:
  // `count` value-initialized (zeroed) elements, owned by the arena.
  template <typename T>
  T* Allocate(std::size_t count) {
    T* block = new T[count]();
    blocks_.emplace_back(block, [](void* p) { delete[] static_cast<T*>(p); });
    return block;
  }

 private:
  std::vector<std::unique_ptr<void, void (*)(void*)>> blocks_;
};

}  // namespace vfleet::transport::cyclonedds
