# tests/analysis/shin: the shin's topopt Problem from the design's `shin:` section, and its
# strength and stiffness checks.
blue_add_test(NAME test_analysis_shin
  SOURCES shin_problem.test.cpp shin_checks.test.cpp
  LIBS blue::analysis)
