#pragma once
/// Peak resident set size of this process [bytes]: VmHWM of /proc/self/status (Linux), 0 where
/// it cannot be read. Shared by the benchmark programs of tools/bench/.
#include <cstdlib>
#include <fstream>
#include <string>

namespace blue::bench {

inline double peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) * 1024.0;
  return 0;
}

}  // namespace blue::bench
