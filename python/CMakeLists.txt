# `import blue`: the Python module over the library floors (pybind11). Built when pybind11 is
# found (Debian: pybind11-dev, which tools/install-deps.sh installs); skipped with a message
# otherwise. The module is written to the top of the build tree, so that
#   cd build && python3 -c "import blue; print(blue.check().verdict)"
# works as is (from elsewhere: PYTHONPATH=build). It imports numpy only when an array is
# returned, so `import blue` and `blue.check().verdict` also work on an interpreter without
# numpy; tests/python runs with the interpreter found here (pytest, numpy, matplotlib).
#
# Interpreter: Debian's /usr/bin/python3 when present (apt gives it numpy, pytest and
# matplotlib), not a pyenv or conda one that comes first on PATH; -DPython3_EXECUTABLE=...
# chooses another. Any CPython of the same minor version imports the module.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of `import blue` and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "blue: no pybind11 or Python 3 development files: `import blue` not built "
                 "(tools/install-deps.sh installs pybind11-dev and python3-dev)")
  return()
endif()

pybind11_add_module(blue_python
  module.cpp
  convert.cpp
  bind_design.cpp
  bind_mass.cpp
  bind_topopt.cpp
  bind_check.cpp
  check_entry.cpp)
set_target_properties(blue_python PROPERTIES
  OUTPUT_NAME blue
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(blue_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(blue_python PRIVATE blue::reports blue::check blue::analysis blue::topopt blue::meshes
                                          blue::core nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(blue_python PRIVATE BLUE_VERSION="${PROJECT_VERSION}")
blue_warnings(blue_python)
