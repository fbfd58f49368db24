#include "topopt/output/history_writer.hpp"
#include "core/json_text.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "core/atomic_file.hpp"

namespace blue::topopt {

void write_history_csv(const std::filesystem::path& path, const SimpResult& r) {
  write_file_atomically(path, [&](std::ostream& o) {
    o << "iteration,compliance_J,volume_fraction,change,beta,seconds,linear_iterations\n";
    char line[256];
    for (const IterationRecord& it : r.history) {
      char beta[32] = "";
      if (std::isfinite(it.beta)) std::snprintf(beta, sizeof beta, "%.6g", it.beta);
      std::snprintf(line, sizeof line, "%d,%.10g,%.6f,%.6f,%s,%.6g,%d\n", it.iteration, it.compliance,
                    it.volume_fraction, it.change, beta, it.seconds, it.linear_iterations);
      o << line;
    }
  });
}

void write_result_json(const std::filesystem::path& path, const SimpResult& r) {
  write_text_atomically(path, json_text(to_json(r)) + "\n");
}

}  // namespace blue::topopt
