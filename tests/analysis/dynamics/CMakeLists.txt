# Tests of analysis/dynamics (one Catch2 executable; every TEST_CASE is a CTest test).
blue_add_test(NAME test_dynamics
  SOURCES
    model.test.cpp
    actuator.test.cpp
    simulate.test.cpp
    blue_design.test.cpp
    export.test.cpp
    crba.test.cpp
    stances.test.cpp
    tree.test.cpp
    contact.test.cpp
    motion.test.cpp
    mirror.test.cpp
    impact.test.cpp
    flight.test.cpp
    brushless.test.cpp
  LIBS blue::analysis blue::check)

# The MJCF export checked by MuJoCo itself (Debian libmujoco-dev, tools/install-deps.sh). Without
# MuJoCo the tests print "BLUE_TEST_SKIPPED: ..." and CTest reports them as skipped, not passed.
find_path(BLUE_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(BLUE_MUJOCO_LIBRARY mujoco)
blue_add_test(NAME test_dynamics_mujoco
  SOURCES mujoco.test.cpp
  LIBS blue::analysis blue::check
  PROPERTIES SKIP_REGULAR_EXPRESSION "BLUE_TEST_SKIPPED:")
if(BLUE_MUJOCO_INCLUDE_DIR AND BLUE_MUJOCO_LIBRARY)
  message(STATUS "MuJoCo: ${BLUE_MUJOCO_LIBRARY} (the MJCF export is checked against it)")
  target_include_directories(test_dynamics_mujoco PRIVATE ${BLUE_MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_dynamics_mujoco PRIVATE ${BLUE_MUJOCO_LIBRARY})
  target_compile_definitions(test_dynamics_mujoco PRIVATE BLUE_HAVE_MUJOCO=1)
else()
  message(STATUS "MuJoCo not found (libmujoco-dev): the MJCF-against-MuJoCo tests will be skipped")
endif()
