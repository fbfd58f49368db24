# tests/topopt: test executables of this module (blue_add_test(...)).
blue_add_test(NAME test_topopt
  SOURCES fe.test.cpp filter.test.cpp simp.test.cpp simp3d.test.cpp output.test.cpp
          stress.test.cpp am_filter.test.cpp
          test_mgcg_quad4.cpp filter_split.test.cpp
  LIBS blue::topopt)
# The `blue topopt` command, in-process (needs the whole blue_cli).
blue_add_test(NAME test_topopt_cli
  SOURCES cli.test.cpp cli_stress.test.cpp cli_petsc.test.cpp
  LIBS blue_cli)
# Symmetry planes (H9): half problems against full runs, and the CLI's --symmetry with --stl.
blue_add_test(NAME test_topopt_symmetry
  SOURCES test_symmetry.cpp
  LIBS blue_cli)
add_subdirectory(mgcg)  # multigrid-CG solver tests (H7): test_topopt_mgcg
add_subdirectory(petsc)  # PETSc/MPI backend tests: test_topopt_petsc under mpiexec (when PETSc is found)
