#!/usr/bin/env bash
# Runs bench_petsc (blue's PETSc backend) next to TopOpt_in_PETSc (Aage et al. 2015, built by
# you from its public source OUTSIDE this repository, against the same PETSc) on the same grid,
# ranks and machine, alternating the programs run by run so both see the same machine load:
#
#   PEER=/path/to/TopOpt_in_PETSc/topopt tools/bench/petsc/compare_peer.sh NELX NELY NELZ RANKS [ITERS] [RUNS]
#
# Both: top3d-like cantilever settings (volfrac 0.3, penal 3, density filter of radius 1.5
# elements, domain 2:1:1 as the peer's default), ITERS design iterations (default 5), best of
# RUNS (default 3) of the mean wall time of iterations 2..ITERS. The peer runs with its own
# linear solver settings (FGMRES + PCMG, GMRES/SOR smoothers, rtol 1e-5) and again at rtol 1e-8
# (blue's tolerance); blue runs CG + PCMG at rtol 1e-8. The peer's VTK and restart files go to
# a scratch folder. Prints one line per program: s/iteration, us/element-iteration.
set -euo pipefail
if [ $# -lt 4 ]; then sed -n 2,15p "$0"; exit 2; fi
nx=$1 ny=$2 nz=$3 ranks=$4 iters=${5:-5} runs=${6:-3}
here=$(cd "$(dirname "$0")/../../.." && pwd)
bench=${BLUE_BENCH:-$here/build/tools/bench/bench_petsc}
peer=${PEER:?set PEER to the TopOpt_in_PETSc executable}
mpirun=${MPIRUN:-mpirun}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
nel=$((nx * ny * nz))
# Peer: nodes, levels (the grid must halve nlvls-1 times), physical filter radius 1.5 h (h = 2 / nx).
levels=1
while [ $((nx % (1 << levels))) -eq 0 ] && [ $((ny % (1 << levels))) -eq 0 ] && [ $((nz % (1 << levels))) -eq 0 ] &&
      [ $((nz >> levels)) -ge 2 ] && [ $levels -lt 5 ]; do levels=$((levels + 1)); done
rmin=$(awk -v n="$nx" 'BEGIN { printf "%.10g", 1.5 * 2.0 / n }')
peer_run() {  # mean time of iterations 2..N from the peer's "time:" column
  (cd "$scratch" && rm -f Restart* output* && "$mpirun" -n "$ranks" --oversubscribe "$peer" -nx $((nx + 1)) -ny $((ny + 1)) \
      -nz $((nz + 1)) -nlvls "$levels" -volfrac 0.3 -penal 3 -rmin "$rmin" -filter 1 -maxItr "$iters" -restart 0 \
      -workdir "$scratch" "$@" 2>&1) |
    awk -F'time: ' '/^It\.:/ { n++; if (n > 1) { s += $2; k++ } } END { if (k == 0) print "nan"; else printf "%.6f\n", s / k }'
}
best_blue=1e300 best_peer=1e300 best_peer8=1e300
for r in $(seq "$runs"); do
  t=$("$mpirun" -n "$ranks" --oversubscribe "$bench" "$nx" "$ny" "$nz" --iters "$iters" --runs 1 |
      awk '/^best: petsc/ { print $(NF-5) }')
  best_blue=$(awk -v a="$t" -v b="$best_blue" 'BEGIN { print (a < b ? a : b) }')
  t=$(peer_run)
  best_peer=$(awk -v a="$t" -v b="$best_peer" 'BEGIN { print (a < b ? a : b) }')
  t=$(peer_run -ksp_rtol 1e-8)
  best_peer8=$(awk -v a="$t" -v b="$best_peer8" 'BEGIN { print (a < b ? a : b) }')
done
for row in "blue petsc (CG+PCMG, rtol 1e-8):$best_blue" "TopOpt_in_PETSc (rtol 1e-5, its default):$best_peer" \
           "TopOpt_in_PETSc (rtol 1e-8):$best_peer8"; do
  name=${row%:*} t=${row##*:}
  awk -v n="$name" -v t="$t" -v e="$nel" -v k="$ranks" -v x="$nx" -v y="$ny" -v z="$nz" \
    'BEGIN { printf "%dx%dx%d, %d ranks, %-40s %.4f s/iteration  %.3f us/element-iteration\n", x, y, z, k, n, t, 1e6 * t / e }'
done
