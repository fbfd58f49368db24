# analysis/identify: bench logs in, identified actuator parameters out (sources of blue::analysis).
target_sources(blue_analysis PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_log.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parameter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_tests_spec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_tests.cpp)
# The fit's optimiser (BOBYQA).
target_link_libraries(blue_analysis PRIVATE ${NLOPT_LIBRARIES})
if(TARGET NLopt::nlopt)
  target_link_libraries(blue_analysis PRIVATE NLopt::nlopt)
endif()
