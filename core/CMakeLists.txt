# blue::core — the ground every other folder stands on: errors (InputError, ComputationError),
# SI units and their parser, text helpers and "did you mean" hints, atomic file writes, big
# vectors with huge pages, resource guards, and the Check every check returns. Knows no robot.
add_library(blue_core
  units.cpp
  text.cpp
  check_result.cpp
  format.cpp
  check_json.cpp)
add_library(blue::core ALIAS blue_core)
target_include_directories(blue_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(blue_core PUBLIC cxx_std_17)
blue_warnings(blue_core)
target_link_libraries(blue_core PUBLIC nlohmann_json::nlohmann_json)
