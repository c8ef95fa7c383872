# Test executables, one per top-level folder, each globbing its test files.
# TEAMD_BINARY and TEAMD_SOURCE_DIR let end-to-end tests run the real teamd binary.
function(teamd_test_suite name dir)
  file(GLOB_RECURSE suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT suite_sources)
    return()
  endif()
  add_executable(${name} ${suite_sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TEAMD_BINARY="$<TARGET_FILE:teamd>"
    TEAMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} teamd)
  teamd_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

teamd_test_suite(interpreter_tests interpreter teamd_interpreter)
if(TARGET teamd_nxt_bridge)
  teamd_test_suite(nxt_bridge_tests nxt_bridge teamd_nxt_bridge)
endif()
if(TARGET teamd_teamwork)
  teamd_test_suite(teamwork_tests teamwork teamd_teamwork)
endif()
if(TARGET teamd_nxt_bridge)
  # Reliability: fuzz regressions (fuzz/entries.cpp, the fuzzers' entry functions), resource
  # bounds and security checks through the real runtime and the teamd binary.
  teamd_test_suite(reliability_tests reliability teamd_interpreter teamd_nxt_bridge)
  if(TARGET reliability_tests)
    target_sources(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/entries.cpp)
    target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()
endif()
