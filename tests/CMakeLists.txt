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
