#pragma once
// What the fuzz targets share: a check that traps (libFuzzer then keeps the input as a
// reproducer), and a scratch file for the readers that take a path rather than bytes.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace vfleet::fuzz {

inline void Require(bool condition) {
  if (!condition) __builtin_trap();
}

// One file for this process's inputs, in a folder of its own (a scenario names mission files
// relative to its own folder); both go at exit.
class ScratchFile {
 public:
  // Call once, from LLVMFuzzerInitialize.
  static void Create(const std::string& name) {
    char dir[] = "/tmp/vfleet-fuzz-XXXXXX";
    if (mkdtemp(dir) == nullptr) std::abort();
    Dir() = dir;
    Path() = Dir() + "/" + name;
    std::atexit([] {
      std::remove(Path().c_str());
      rmdir(Dir().c_str());
    });
  }
  // The input's bytes in the file; its path.
  static const std::string& Write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(Path().c_str(), "wb");
    if (f == nullptr) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    if (std::fclose(f) != 0) std::abort();
    return Path();
  }

 private:
  static std::string& Dir() {
    static std::string dir;
    return dir;
  }
  static std::string& Path() {
    static std::string path;
    return path;
  }
};

}  // namespace vfleet::fuzz
