// bench_size [--quick] [--threads N]: `blue size` throughput and memory.
//   1) the default space of the embedded BLUE design (what `blue size` searches with no --vary):
//      candidates screened, pipeline runs, candidates per second, baseline and confirmation time;
//   2) a 10,000-candidate space (the default motors and current limits x belt widths x shaft
//      seats x a range of base section moduli): resident memory sampled every 1,000 candidates,
//      so that growth over the run shows (it should stay flat: the search keeps bounded lists).
// Timings are this machine's; nothing here is asserted.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/design/design.hpp"
#include "check/sizing/search.hpp"

namespace {

// Resident set size [MiB] from /proc/self/statm.
double rss_mib() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void report(const char* name, const blue::sizing::SearchResult& r) {
  std::printf("%s: %llu candidates (%llu pipeline runs, %llu pass, %llu errors)\n", name, r.screened, r.outer_runs,
              r.passing, r.errors);
  std::printf("  baseline full check %.2f s; screening %.2f s = %.1f candidates/s (%.3f s per pipeline run); "
              "confirmation %zu full checks in %.2f s (%.2f s each)\n",
              r.baseline_seconds, r.screening_seconds, r.screened / r.screening_seconds,
              r.screening_seconds / std::max<unsigned long long>(1, r.outer_runs), r.confirmations.size(),
              r.confirm_seconds, r.confirmations.empty() ? 0.0 : r.confirm_seconds / r.confirmations.size());
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) threads = std::atoi(argv[++i]);
  }
  const blue::design::Design d = blue::design::load_embedded_design();
  {
    // What one inner (closed-form) candidate costs: loading the design with its overrides.
    const auto t0 = std::chrono::steady_clock::now();
    const int n = 50;
    for (int i = 0; i < n; ++i)
      (void)blue::design::load_design_text(d.text, d.source_file,
                                           {{"transmission.stages.stage1.belt_width", "6.35 mm"}});
    std::printf("load_design_text of the embedded design with one override: %.2f ms\n",
                1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n);
  }
  blue::sizing::SearchOptions o;
  o.threads = threads;
  o.confirm = 1;
  o.max_confirm_runs = 1;

  // 1) The default space.
  if (!quick) {
    const blue::sizing::Space s = blue::sizing::default_space(d);
    std::printf("default space of the embedded BLUE design: %llu candidates, %zu variables, %d thread(s)\n",
                s.size(), s.variables.size(), threads);
    const blue::sizing::SearchResult r = blue::sizing::run_search(d, s, o);
    report("default space", r);
  }

  // 2) 10,000 candidates: memory sampled every 1,000.
  std::vector<std::string> vary = {"motor=pololu_37d_12v_50,pololu_37d_12v_70",
                                   "transmission.stages.stage1.belt_width=6.35mm,7.9375mm,9.525mm",
                                   "transmission.stages.stage2.belt_width=6.35mm,7.9375mm,9.525mm",
                                   "transmission.transmission_shaft.sections.0.diameter&"
                                   "transmission.transmission_shaft.sections.2.diameter=5mm,6mm",
                                   quick ? "printed_parts.base.section_modulus=1e-7m^3:2.9e-6m^3:1e-7m^3"
                                         : "printed_parts.base.section_modulus=1e-7m^3:2.78e-5m^3:1e-7m^3"};
  const blue::sizing::Space s = blue::sizing::build_space(d, vary, /*defaults=*/false);
  std::vector<std::pair<unsigned long long, double>> samples;
  samples.emplace_back(0, rss_mib());
  o.on_candidate = [&](unsigned long long n) {
    if (n % 1000 == 0) samples.emplace_back(n, rss_mib());
  };
  std::printf("memory space: %llu candidates, %d thread(s)\n", s.size(), threads);
  const blue::sizing::SearchResult r = blue::sizing::run_search(d, s, o);
  report("memory space", r);
  std::printf("  resident memory [MiB] by candidates screened:");
  for (const auto& [n, m] : samples) std::printf(" %llu:%.1f", n, m);
  std::printf("\n");
  if (samples.size() > 2)
    std::printf("  growth from candidate %llu to %llu: %.2f MiB\n", samples[1].first, samples.back().first,
                samples.back().second - samples[1].second);
  return 0;
}
