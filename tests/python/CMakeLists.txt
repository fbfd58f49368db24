# The tests of `import blue` (pytest), as one CTest test: tools/run-tests.sh and CI run them
# with the rest. They compare the module with the built `blue` program (BLUE_EXE) and run
# examples/sweep_link_length.py.
add_test(NAME "python: pytest tests/python"
         COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties("python: pytest tests/python" PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};BLUE_EXE=$<TARGET_FILE:blue>;MPLBACKEND=Agg;OMP_WAIT_POLICY=passive"
  TIMEOUT 900)
