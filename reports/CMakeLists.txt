# blue::reports — the Results of a `blue check` run and its renderings: JSON, HTML,
# Markdown, SVG figures. Computes nothing new.
add_library(blue_reports
  results.cpp
  views.cpp
  render.cpp
  svg_plot.cpp
  fit_figure.cpp
  bench_tests.cpp
  assumptions.cpp
  review.cpp
  diff.cpp
  input_sources.cpp)
add_library(blue::reports ALIAS blue_reports)
target_include_directories(blue_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blue_reports PUBLIC blue::analysis blue::topopt blue::meshes nlohmann_json::nlohmann_json fmt::fmt)
target_compile_features(blue_reports PUBLIC cxx_std_17)
blue_warnings(blue_reports)

# Provenance: the tool version (configure time) and the git revision and build state (clean,
# dirty or unknown), captured at build time into build_info.hpp by cmake/BlueBuildInfo.cmake.
set(BLUE_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/reports/build_info.hpp)
add_custom_target(blue_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${BLUE_BUILD_INFO}
          -P ${PROJECT_SOURCE_DIR}/cmake/BlueBuildInfo.cmake
  BYPRODUCTS ${BLUE_BUILD_INFO}
  COMMENT "git state of the source tree (build_info.hpp)")
add_dependencies(blue_reports blue_build_info)
target_include_directories(blue_reports PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(results.cpp PROPERTIES COMPILE_DEFINITIONS "BLUE_VERSION=\"${PROJECT_VERSION}\"")
