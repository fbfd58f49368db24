blue_add_test(NAME test_stress
  SOURCES printed_part.test.cpp
  LIBS blue::analysis blue::check)
