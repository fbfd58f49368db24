if(TARGET blue_gait)
  blue_add_test(NAME test_gait
    SOURCES gait_model.test.cpp gait_spec.test.cpp gait_problem.test.cpp
    LIBS blue::gait blue::analysis blue::check)
endif()
