# A test's CTest limit: 120 s, three times that under an emulator (scripts/cross: its tests of
# missions written for real time run them at a quarter of the speed, sanitizer_pace.h).
if(teamd_emulator)
  set(teamd_test_timeout 360)
else()
  set(teamd_test_timeout 120)
endif()

# Test executables, one per top-level folder, each globbing its test files.
# TEAMD_BINARY and TEAMD_SOURCE_DIR let end-to-end tests run the real teamd binary.
function(teamd_test_suite name dir)
  file(GLOB_RECURSE suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT suite_sources)
    return()
  endif()
  add_executable(${name} ${suite_sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # sanitizer_pace.h
  target_compile_definitions(${name} PRIVATE
    TEAMD_BINARY="${teamd_command}"
    TEAMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<BOOL:${teamd_emulator}>:TEAMD_UNDER_EMULATOR=1>)  # sanitizer_pace.h
  add_dependencies(${name} teamd)
  teamd_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${teamd_test_timeout})
endfunction()

# The tests are white-box: they link the libraries' private headers (*_internals) too.
teamd_test_suite(interpreter_tests interpreter teamd_interpreter_internals)
teamd_test_suite(allocation_tests allocation teamd_interpreter_internals)  # counts operator new (issue 18)
teamd_test_suite(test_command_tests test_command teamd_interpreter_internals)  # `teamd test`
teamd_test_suite(inspector_tests inspector teamd_inspector teamd_interpreter_internals)  # --inspect (docs/inspector.md)
include(${CMAKE_CURRENT_SOURCE_DIR}/inspector_browser/browser.cmake)  # the inspector in chromium
if(TARGET teamd_nxt_bridge)
  teamd_test_suite(nxt_bridge_tests nxt_bridge teamd_nxt_bridge_internals teamd_interpreter_internals)
  if(TARGET nxt_bridge_tests AND TARGET fake-nxt)
    target_compile_definitions(nxt_bridge_tests PRIVATE FAKE_NXT_BINARY="${fake_nxt_command}")
    add_dependencies(nxt_bridge_tests fake-nxt)
  endif()
endif()
if(TARGET teamd_teamwork)
  teamd_test_suite(teamwork_tests teamwork teamd_teamwork_internals teamd_interpreter_internals)
endif()
if(TEAMD_TSAN)
  # ThreadSanitizer (scripts/sanitize tsan): the runtime's tests (multi-threaded runs, the
  # teamd command) and the scheduler's as a binary of their own; the rest of interpreter_tests
  # runs on one thread.
  add_executable(runtime_tests interpreter/runtime_test.cpp interpreter/scheduler_test.cpp)
  target_link_libraries(runtime_tests PRIVATE teamd_interpreter_internals GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(runtime_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(runtime_tests PRIVATE
    TEAMD_BINARY="${teamd_command}" TEAMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(runtime_tests teamd)
  teamd_warnings(runtime_tests)
  gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${teamd_test_timeout})
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/rescue.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/command_line.cmake)

# The whole programs bench/ times, run to completion with the real binary (the ring with
# 50,000 hops instead of 500,000 to keep CI short): exit status 0 and the final line.
function(teamd_program_test name regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" "-DEXPECTED_REGEX=${regex}"
           -P ${PROJECT_SOURCE_DIR}/cmake/run_and_match.cmake)
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endfunction()
# The shipped missions pass `teamd check` without a warning (their agent options are all
# teamd's or the NXT bridge's).
add_test(NAME rescue_checks_without_warnings
         COMMAND ${teamd_command} check ${PROJECT_SOURCE_DIR}/agents/rescue.mas2j)
set_tests_properties(rescue_checks_without_warnings PROPERTIES
  FAIL_REGULAR_EXPRESSION "warning|error")
teamd_program_test(bench_counter_runs_to_completion "\\[counter\\] counted to 1000000\n$"
  ${teamd_command} ${CMAKE_CURRENT_SOURCE_DIR}/programs/counter/counter.mas2j --threads 1 --max-time 60)
teamd_program_test(bench_ring_500_agents_runs_to_completion
  "^\\[ring1\\] all 500 agents ready, sending token\\(50000\\) to ring2\n\\[ring[0-9]+\\] token reached 0\n$"
  ${teamd_command} ${CMAKE_CURRENT_SOURCE_DIR}/programs/ring/ring.mas2j --threads 2 --max-time 60)
# The benchmark suite in its small size (issue 5: correctness only, no timing asserted):
# every bench/programs program, the reaction-latency run included, must exit 0 and print
# its completion line. A crash at exit (the heap corruption session 1's bench runs hit)
# fails it too.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TEAMD_BENCH AND TARGET fake-nxt)  # nxt_latency: bench/
  add_test(NAME bench_suite_quick_runs_every_program
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/run_bench.py --quick --skip micro
                   --no-doc --build-dir ${CMAKE_BINARY_DIR} "--emulator=${teamd_emulator_text}")
  set_tests_properties(bench_suite_quick_runs_every_program PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
option(TEAMD_RELIABILITY_TESTS "Build and run tests/reliability (bounds, faults, security, fuzz regressions)" ON)
if(TARGET teamd_nxt_bridge AND TEAMD_RELIABILITY_TESTS)
  # Reliability: fuzz regressions (fuzz/entries.cpp, the fuzzers' entry functions), resource
  # bounds and security checks through the real runtime and the teamd binary.
  teamd_test_suite(reliability_tests reliability teamd_interpreter_internals teamd_nxt_bridge_internals)
  if(TARGET reliability_tests)
    target_sources(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/entries.cpp)
    target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
    if(TARGET fake-nxt)
      target_compile_definitions(reliability_tests PRIVATE FAKE_NXT_BINARY="${fake_nxt_command}")
      add_dependencies(reliability_tests fake-nxt)
    endif()
  endif()
endif()

# The staged install (cmake/install_test.cmake): cmake --install into a DESTDIR, the installed
# teamd on the rescue mission with its installed library, examples/embedding built against
# the installed package with find_package(teamd). Not in sanitizer builds (the example is
# built without the sanitizer runtime).
if(NOT TEAMD_ASAN AND NOT TEAMD_TSAN AND NOT TEAMD_FUZZ AND TARGET fake-nxt)
  add_test(NAME install_staged_and_find_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/install-test "-DGENERATOR=${CMAKE_GENERATOR}"
                   -DCXX=${CMAKE_CXX_COMPILER} "-DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}"
                   "-DEMULATOR=${teamd_emulator}" -P ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)
  set_tests_properties(install_staged_and_find_package PROPERTIES TIMEOUT 300)
endif()

# The Jason conformance corpus (../shared/conformance beside the checkout), one CTest test
# per program: same stdout and exit status as Jason 3.3.
set(conformance_dir ${PROJECT_SOURCE_DIR}/../shared/conformance)
if(EXISTS ${conformance_dir}/check)
  file(GLOB conformance_programs LIST_DIRECTORIES true ${conformance_dir}/f_*)
  foreach(program_dir ${conformance_programs})
    get_filename_component(program ${program_dir} NAME)
    add_test(NAME conformance_${program}
             COMMAND bash ${conformance_dir}/check -r "${teamd_command} --threads 1" ${program})
    set_tests_properties(conformance_${program} PROPERTIES
      PASS_REGULAR_EXPRESSION "^PASS ${program}\n1 passed, 0 failed" TIMEOUT 90)
    # And `teamd check` accepts the project and the agents it reaches (status 0; warnings,
    # such as the corpus's deliberate singleton variables, are allowed).
    add_test(NAME conformance_check_${program}
             COMMAND ${teamd_command} check ${program_dir}/${program}.mas2j)
    set_tests_properties(conformance_check_${program} PROPERTIES TIMEOUT 30)
  endforeach()
endif()

# Programs with the output Jason 3.3.2 gives them (tests/jason/NAME: a .mas2j, its .asl files,
# expected.txt and expected.rc recorded with scripts/jason-expect): one test each, run through
# the real teamd and compared as tests/jason/run_program.sh says.
file(GLOB jason_programs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jason/*)
foreach(program_dir ${jason_programs})
  if(IS_DIRECTORY ${program_dir} AND EXISTS ${program_dir}/expected.txt)
    get_filename_component(program ${program_dir} NAME)
    add_test(NAME jason_${program}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jason/run_program.sh ${teamd_command} ${program_dir})
    set_tests_properties(jason_${program} PROPERTIES TIMEOUT 60)
  endif()
endforeach()

# The public API (include/teamd/): every header compiles on its own, and the include rules
# of the seams hold (scripts/check-includes: nothing outside interpreter/ includes agent/,
# logic/ or mas/; public headers and examples/embedding include only <teamd/...>).
file(GLOB teamd_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/teamd/*.h)
set(teamd_public_header_sources "")
foreach(header ${teamd_public_headers})
  get_filename_component(name ${header} NAME_WE)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/public_headers/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <teamd/${name}.h>  // alone, nothing before it\n")
  list(APPEND teamd_public_header_sources ${source})
endforeach()
add_library(public_headers_compile_alone OBJECT ${teamd_public_header_sources})
set_target_properties(public_headers_compile_alone PROPERTIES UNITY_BUILD OFF)
target_link_libraries(public_headers_compile_alone PRIVATE teamd_interpreter)
teamd_warnings(public_headers_compile_alone)
add_test(NAME include_rules COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-includes)

# tests/transport: agents on several hosts (in-process LocalBus; MQTT against a real broker).
teamd_test_suite(transport_tests transport teamd_interpreter)
if(TARGET transport_tests AND TARGET teamd_transport)
  find_program(TEAMD_MOSQUITTO mosquitto PATHS /usr/sbin /usr/local/sbin)
  target_link_libraries(transport_tests PRIVATE teamd_transport teamd_interpreter_internals)
  target_compile_definitions(transport_tests PRIVATE TEAMD_HAVE_MQTT=1 MOSQUITTO_BINARY="${TEAMD_MOSQUITTO}")
  if(TARGET fake-nxt)
    target_compile_definitions(transport_tests PRIVATE FAKE_NXT_BINARY="${fake_nxt_command}")
    add_dependencies(transport_tests fake-nxt)
  endif()
endif()
