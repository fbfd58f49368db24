# Tests that read the shared real meshes print BLUE_TEST_SKIPPED: when ../shared is absent
# (tests/meshes/test_util.hpp); CTest then reports them as skipped.
blue_add_test(NAME test_mass
  SOURCES mass_properties.test.cpp bodies.test.cpp mesh_part.test.cpp
  LIBS blue::analysis blue::check
  PROPERTIES SKIP_REGULAR_EXPRESSION "BLUE_TEST_SKIPPED:")
