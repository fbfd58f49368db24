# blue::analysis — the Design and every physics calculation (belts, shafts, printed-part
# stresses, mass properties, dynamics and motors). Prints nothing.
add_library(blue_analysis
  design/design_node.cpp
  design/expression.cpp
  design/overrides.cpp
  design/sources.cpp
  design/yaml_lint.cpp
  design/design.cpp
  design/sha256.cpp
  design/urdf_import.cpp
  materials/material.cpp
  materials/strength_validity.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_design.cpp)
add_library(blue::analysis ALIAS blue_analysis)

# The BLUE design ships inside the binary: blue.yaml becomes a string literal.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/design/blue.yaml BLUE_EMBEDDED_DESIGN_TEXT)
configure_file(design/embedded_design.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_design.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS design/blue.yaml)

target_include_directories(blue_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blue_analysis PUBLIC blue::core blue::meshes blue::topopt Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_features(blue_analysis PUBLIC cxx_std_17)
blue_warnings(blue_analysis)

# URDF import (`blue import urdf`) reads robots with urdfdom (Debian liburdfdom-dev); without it
# the import says so and its tests are skipped.
find_package(urdfdom QUIET)
if(urdfdom_FOUND)
  message(STATUS "urdfdom: found (blue import urdf)")
  target_include_directories(blue_analysis PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(blue_analysis PRIVATE urdfdom::urdfdom_model)
  target_compile_definitions(blue_analysis PUBLIC BLUE_HAVE_URDFDOM=1)
else()
  message(STATUS "urdfdom not found (liburdfdom-dev): blue import urdf is disabled")
endif()

# Each capability folder adds its sources with target_sources(blue_analysis PRIVATE ...).
add_subdirectory(belt)
add_subdirectory(shaft)
add_subdirectory(stress)
add_subdirectory(shin)
add_subdirectory(mass)
add_subdirectory(dynamics)
add_subdirectory(loads)
add_subdirectory(identify)
add_subdirectory(gait)
