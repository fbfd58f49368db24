blue_add_test(NAME test_core
  SOURCES units.test.cpp check_result.test.cpp design/design.test.cpp design/expression.test.cpp design/sources.test.cpp
          utf8.test.cpp file_guard.test.cpp output_folder.test.cpp design/hardening.test.cpp
  LIBS blue::analysis)
# Capability folders register their own test executables.
foreach(sub belt shaft stress shin mass dynamics loads identify gait)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
