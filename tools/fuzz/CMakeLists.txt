# libFuzzer targets, built only with -DBLUE_FUZZ=ON and clang (cmake/BlueHelpers.cmake adds
# -fsanitize=fuzzer-no-link,address,undefined to everything). Run them with run_fuzzers.sh.
add_library(blue_fuzz_entry STATIC fuzz_entry_points.cpp)
target_include_directories(blue_fuzz_entry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blue_fuzz_entry PUBLIC blue::analysis blue::meshes)

set(BLUE_FUZZ_TARGETS units design stl_binary stl_ascii mesh expression bench_log)
foreach(t IN LISTS BLUE_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE blue_fuzz_entry)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  list(APPEND BLUE_FUZZ_EXES fuzz_${t})
endforeach()
add_custom_target(fuzzers DEPENDS ${BLUE_FUZZ_EXES})
