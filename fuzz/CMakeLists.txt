# libFuzzer targets (clang only): configure with
#   CC=clang CXX=clang++ cmake -DTEAMD_FUZZ=ON -DTEAMD_TESTS=OFF -DTEAMD_BENCH=OFF
# The whole project is then compiled with -fsanitize=fuzzer-no-link,address,undefined (root
# CMakeLists.txt); each fuzz_<target> links libFuzzer's main. scripts/fuzz runs them.
set(teamd_fuzz_targets asl mas2j packet mutf8 teamd_profile legacy_profile message)

add_library(teamd_fuzz_entries STATIC entries.cpp)
target_include_directories(teamd_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teamd_fuzz_entries PUBLIC teamd_interpreter_internals teamd_nxt_bridge_internals)
teamd_warnings(teamd_fuzz_entries)

foreach(target IN LISTS teamd_fuzz_targets)
  add_executable(fuzz_${target} fuzz_target.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE TEAMD_FUZZ_TARGET=${target})
  target_link_libraries(fuzz_${target} PRIVATE teamd_fuzz_entries)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  teamd_warnings(fuzz_${target})
endforeach()
