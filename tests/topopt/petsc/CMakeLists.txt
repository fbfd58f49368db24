# PETSc backend tests (topopt/petsc): one binary, run by CTest under mpiexec with 1, 2 and 4
# ranks (4 oversubscribed on small machines: only the quick cases). Only when PETSc is built.
if(TARGET blue_topopt_petsc AND BLUE_MPIEXEC)
  add_executable(test_topopt_petsc simp_petsc.test.cpp)
  target_link_libraries(test_topopt_petsc PRIVATE blue_test_main blue::topopt_petsc blue::analysis)
  target_compile_definitions(test_topopt_petsc PRIVATE BLUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  blue_warnings(test_topopt_petsc)
  # Open MPI refuses root without these (CI containers run as root); harmless otherwise.
  set(_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  add_test(NAME "test_topopt_petsc: mpiexec -n 1" COMMAND ${BLUE_MPIEXEC} -n 1 $<TARGET_FILE:test_topopt_petsc>
           "[petsc]~[paper]")
  add_test(NAME "test_topopt_petsc: mpiexec -n 2" COMMAND ${BLUE_MPIEXEC} -n 2 $<TARGET_FILE:test_topopt_petsc>
           "[petsc]")
  add_test(NAME "test_topopt_petsc: mpiexec -n 4 (quick cases)" COMMAND ${BLUE_MPIEXEC} -n 4 --oversubscribe
           $<TARGET_FILE:test_topopt_petsc> "[quick]")
  set_tests_properties("test_topopt_petsc: mpiexec -n 1" "test_topopt_petsc: mpiexec -n 2"
                       "test_topopt_petsc: mpiexec -n 4 (quick cases)"
                       PROPERTIES ENVIRONMENT "${_mpi_env}" LABELS "petsc;mpi" PROCESSORS 2)
endif()
