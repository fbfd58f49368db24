# Benchmarks: separate programs, never timed assertions in tests. Each owner adds its own.
# H4: isosurface + STL export benchmark (bench_isosurface [--quick]).
add_executable(bench_isosurface isosurface/bench_isosurface.cpp)
target_link_libraries(bench_isosurface PRIVATE blue::meshes)
blue_warnings(bench_isosurface)
# H5: dynamics core benchmark (bench_dynamics [--quick]).
add_executable(bench_dynamics dynamics/bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE blue::analysis blue::check)
blue_warnings(bench_dynamics)
# Peer figure for the dynamics core: the same chain in Orocos KDL (bench_kdl [--quick] [--reps N]).
# Optional: built only when KDL is installed (Debian liborocos-kdl-dev; install-deps BLUE_WITH_PEERS=1).
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  find_library(BLUE_KDL_LIBRARY NAMES orocos-kdl)
  add_executable(bench_kdl dynamics/bench_kdl.cpp)
  target_include_directories(bench_kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_kdl PRIVATE blue::analysis blue::check ${BLUE_KDL_LIBRARY})
  set_target_properties(bench_kdl PROPERTIES EXCLUDE_FROM_ALL ON)
  message(STATUS "bench_kdl: Orocos KDL found (build it with --target bench_kdl)")
endif()
# H2: SIMP topology optimization benchmark (bench_topopt [--quick] [--2d|--3d]).
add_executable(bench_topopt topopt/bench_topopt.cpp)
target_link_libraries(bench_topopt PRIVATE blue::topopt)
blue_warnings(bench_topopt)
# H7: multigrid-CG solver benchmark (bench_mgcg NELX NELY NELZ [--iters N] ...).
add_executable(bench_mgcg mgcg/mgcg_bench.cpp)
target_link_libraries(bench_mgcg PRIVATE blue::topopt)
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(bench_mgcg PRIVATE OpenMP::OpenMP_CXX)
endif()
blue_warnings(bench_mgcg)
# Issue 28: the solver's fine product and coarsest band solve against one core's FMA peak.
add_executable(bench_mg_kernels mgcg/kernels_bench.cpp)
target_link_libraries(bench_mg_kernels PRIVATE blue::topopt)
blue_warnings(bench_mg_kernels)
# H3: `blue mass` on a 1M-triangle STL: its stages, its function in process, and the whole
# process (bench_mass [--quick] [--runs N] [--file STL] [--blue PATH]).
add_executable(bench_mass mass/bench_mass.cpp)
target_link_libraries(bench_mass PRIVATE blue::analysis blue::meshes)
target_compile_definitions(bench_mass PRIVATE BLUE_EXE="$<TARGET_FILE:blue>")
add_dependencies(bench_mass blue)
blue_warnings(bench_mass)
# Whole-process `blue check` timing, best of N, interleaving several builds for before/after
# (bench_check [--runs N] [--json-runs M] [--blue PATH]...).
add_executable(bench_check check/bench_check.cpp)
target_link_libraries(bench_check PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(bench_check PRIVATE BLUE_EXE="$<TARGET_FILE:blue>")
blue_warnings(bench_check)
# blue size: screening throughput on the BLUE default space and memory over 10,000 candidates
# (bench_size [--quick] [--threads N]).
add_executable(bench_size size/bench_size.cpp)
target_link_libraries(bench_size PRIVATE blue::check)
blue_warnings(bench_size)
# PETSc backend benchmark (bench_petsc NELX NELY NELZ [--iters N] [--runs R] [--mgcg], under
# mpirun -n K) when PETSc is found; compare_peer.sh runs it next to TopOpt_in_PETSc.
if(TARGET blue_topopt_petsc)
  add_executable(bench_petsc petsc/bench_petsc.cpp)
  target_link_libraries(bench_petsc PRIVATE blue::topopt_petsc)
  blue_warnings(bench_petsc)
endif()
# Gait synthesis (analysis/gait, IPOPT): bench_gait [--quick], BLUE's walk at 11..81 knots.
if(TARGET blue_gait)
  add_executable(bench_gait gait/bench_gait.cpp)
  target_link_libraries(bench_gait PRIVATE blue::gait blue::check)
  blue_warnings(bench_gait)
endif()
