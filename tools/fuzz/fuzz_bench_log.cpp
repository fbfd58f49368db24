// libFuzzer target "bench_log": see tools/fuzz/fuzz_entry_points.hpp and tools/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tools/fuzz/fuzz_entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  blue::fuzz::bench_log_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
