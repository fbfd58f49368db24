# Catch2 tests, one executable per module folder (see cmake/BlueHelpers.cmake).
add_library(blue_test_main STATIC main.cpp)
target_link_libraries(blue_test_main PUBLIC Catch2::Catch2)

add_subdirectory(analysis)
add_subdirectory(meshes)
add_subdirectory(topopt)
add_subdirectory(check)
add_subdirectory(reports)
add_subdirectory(tools)
if(TARGET blue_python)  # `import blue` is built when pybind11 is found (python/)
  add_subdirectory(python)
endif()

# The include graph: no physics file includes the Design back, no loop through it
# (tools/lint/include_graph.py prints the folder graph and its loops).
find_program(BLUE_PYTHON3 NAMES python3)
if(BLUE_PYTHON3)
  add_test(NAME "lint: include graph has no loop through the Design"
           COMMAND ${BLUE_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/lint/include_graph.py ${PROJECT_SOURCE_DIR})
endif()
