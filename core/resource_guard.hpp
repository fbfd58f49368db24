#pragma once
/// Memory guard: every large allocation (topology-optimization grids, mesh triangle counts,
/// simulation lengths) is estimated first and refused when it would not fit, with the
/// estimate and the limit in the message. Header-only so every module can use it.
///
/// The limit is the smaller of the machine's available memory (MemAvailable in /proc/meminfo)
/// and BLUE_MEMORY_LIMIT (bytes, or with a suffix: "4G", "512M"), if that is set.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "core/input_error.hpp"

namespace blue {

/// Parses "4G", "512M", "1048576" into bytes; 0 when empty or malformed.
inline std::uint64_t parse_byte_size(std::string_view s) {
  if (s.empty()) return 0;
  std::uint64_t mult = 1;
  char last = s.back();
  if (last == 'G' || last == 'g') mult = 1ull << 30;
  if (last == 'M' || last == 'm') mult = 1ull << 20;
  if (last == 'K' || last == 'k') mult = 1ull << 10;
  if (mult != 1) s.remove_suffix(1);
  std::uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return 0;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return v * mult;
}

/// A byte count as the guards' messages print it: "1.25 GiB".
inline std::string gib_text(std::uint64_t bytes) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return o.str();
}

/// Bytes the toolkit may allocate in one go (see file comment).
inline std::uint64_t memory_limit_bytes() {
  std::uint64_t limit = 0;
  std::ifstream mi("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (mi >> key >> kb >> unit) {
    if (key == "MemAvailable:") {
      limit = kb * 1024ull;
      break;
    }
  }
  if (limit == 0) limit = 4ull << 30;  // unknown machine: be conservative
  if (const char* env = std::getenv("BLUE_MEMORY_LIMIT")) {
    const std::uint64_t user = parse_byte_size(env);
    if (user > 0 && user < limit) limit = user;
  }
  return limit;
}

/// Throws InputError "<what> needs about X MiB, more than the limit of Y MiB (...)" when
/// `estimate_bytes` exceeds memory_limit_bytes().
inline void require_memory(double estimate_bytes, std::string_view what) {
  const double limit = static_cast<double>(memory_limit_bytes());
  if (estimate_bytes <= limit) return;
  std::ostringstream m;
  m.precision(4);
  m << what << " needs about " << estimate_bytes / (1024.0 * 1024.0) << " MiB, more than the limit of "
    << limit / (1024.0 * 1024.0)
    << " MiB (available memory, or BLUE_MEMORY_LIMIT if smaller): use a coarser grid or a smaller input";
  throw InputError(m.str());
}

}  // namespace blue
