#!/usr/bin/env bash
# Runs one libFuzzer target (or all) for a given time: tools/fuzz/run_fuzzers.sh TARGET SECONDS
#   TARGET   units | design | stl_binary | stl_ascii | mesh | expression | bench_log | all   (all: SECONDS each)
#   SECONDS  wall time per target
# Builds the fuzzers first (clang, -DBLUE_FUZZ=ON) in $BLUE_FUZZ_BUILD (default <repo>/build-fuzz),
# unless BLUE_FUZZ_NO_BUILD=1.
# Seeds: tools/fuzz/corpus/TARGET (checked in, never written) and, for the mesh targets, the
# shared test meshes ($BLUE_SHARED_DIR/testdata/meshes, default <repo>/../shared). New inputs go to
# $BLUE_FUZZ_BUILD/fuzz-corpus/TARGET, crashes/leaks/timeouts to $BLUE_FUZZ_BUILD/fuzz-artifacts/TARGET/.
# Each run appends "target seconds-run cov ft execs findings" to $BLUE_FUZZ_BUILD/fuzz-logs/history.tsv.
# Exit status: 0 no finding, 1 a finding (its file is printed: copy it to tools/fuzz/crashes/TARGET/
# once fixed, so that the replay test keeps it), 2 usage or build error.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="${BLUE_FUZZ_BUILD:-$repo/build-fuzz}"
shared="${BLUE_SHARED_DIR:-$repo/../shared}"
all_targets=(units design stl_binary stl_ascii mesh expression bench_log)

usage() { echo "usage: $0 {units|design|stl_binary|stl_ascii|mesh|expression|bench_log|all} SECONDS" >&2; exit 2; }
[[ $# -eq 2 ]] || usage
target="$1"; seconds="$2"
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -gt 0 ]] || usage
if [[ "$target" == all ]]; then targets=("${all_targets[@]}"); else
  case " ${all_targets[*]} " in *" $target "*) targets=("$target") ;; *) usage ;; esac
fi

# Build (configure once with clang).
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBLUE_FUZZ=ON -DBLUE_BUILD_TESTS=OFF -DBLUE_BUILD_BENCH=OFF >/dev/null || exit 2
fi
# BLUE_FUZZ_NO_BUILD=1 runs the fuzzers as built (e.g. several runs in parallel after one build).
if [[ "${BLUE_FUZZ_NO_BUILD:-0}" != 1 ]]; then
  cmake --build "$build" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null || exit 2
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$build/fuzz-logs"
# BLUE_FUZZ_KEEP_GOING=1: fork mode, go on after a finding (collects every finding of a long run);
# default: stop at the first one (what CI wants).
keep_going=()
[[ "${BLUE_FUZZ_KEEP_GOING:-0}" == 1 ]] && keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
status=0
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"; art="$build/fuzz-artifacts/$t"
  mkdir -p "$work" "$art"
  dirs=("$work" "$here/corpus/$t")
  case "$t" in stl_*|mesh) [[ -d "$shared/testdata/meshes" ]] && dirs+=("$shared/testdata/meshes") ;; esac
  case "$t" in units) max_len=256 ;; design) max_len=16384 ;; bench_log) max_len=16384 ;; *) max_len=8192 ;; esac
  log="$build/fuzz-logs/$t-$(date +%Y%m%d-%H%M%S).log"
  before=$(find "$art" -type f | wc -l)
  marker="$build/fuzz-logs/.start-$t"; touch "$marker"
  echo "fuzz_$t: ${seconds}s, corpus ${dirs[*]}, log $log" >&2
  started=$(date +%s)
  set +e
  "$build/tools/fuzz/fuzz_$t" "${dirs[@]}" "${keep_going[@]}" -dict="$here/dict/$t.dict" -max_total_time="$seconds" \
    -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$art/" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - started ))
  after=$(find "$art" -type f | wc -l)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2); ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$t" "$elapsed" "${cov:-0}" "${ft:-0}" "${execs:-0}" "$((after - before))" \
    >>"$build/fuzz-logs/history.tsv"
  echo "fuzz_$t: exit $rc after ${elapsed}s, cov ${cov:-?} edges, ft ${ft:-?} features, ${execs:-?} runs, $((after - before)) new findings" >&2
  if [[ $rc -ne 0 || $after -gt $before ]]; then
    status=1
    grep -E 'ERROR|SUMMARY|terminate|fuzz promise' "$log" | head -5 >&2 || true
    find "$art" -type f -newer "$marker" >&2 || true
  fi
done
exit $status
