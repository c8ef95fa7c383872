# The inspector in a real browser (browser_test.cpp): Debian's chromium, headless, over the
# DevTools protocol. Reported as skipped (not passed) when chromium is absent; scripts/setup
# installs it, so CI runs it. Screenshots: build/inspector-screenshots/*.png.
find_program(TEAMD_CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT TEAMD_CHROMIUM)
  set(TEAMD_CHROMIUM "")
endif()
add_executable(inspector_browser_test ${CMAKE_CURRENT_LIST_DIR}/browser_test.cpp)
target_link_libraries(inspector_browser_test PRIVATE nlohmann_json::nlohmann_json Boost::boost Threads::Threads
                      GTest::gtest GTest::gtest_main)
target_include_directories(inspector_browser_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(inspector_browser_test PRIVATE
  TEAMD_BINARY="${teamd_command}" TEAMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEAMD_BUILD_DIR="${PROJECT_BINARY_DIR}" TEAMD_CHROMIUM="${TEAMD_CHROMIUM}")
add_dependencies(inspector_browser_test teamd)
teamd_warnings(inspector_browser_test)
add_test(NAME inspector_browser COMMAND inspector_browser_test)
set_tests_properties(inspector_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The command line's rules: a non-loopback address without a token is refused at start.
add_test(NAME inspect_refuses_a_public_address_without_a_token
         COMMAND ${teamd_command} ${PROJECT_SOURCE_DIR}/bench/programs/counter/counter.mas2j --inspect 0.0.0.0:0)
set_tests_properties(inspect_refuses_a_public_address_without_a_token PROPERTIES
  PASS_REGULAR_EXPRESSION "teamd: --inspect 0.0.0.0: not a loopback address; give --inspect-token")
add_test(NAME inspect_rejects_a_bad_address
         COMMAND ${teamd_command} ${PROJECT_SOURCE_DIR}/bench/programs/counter/counter.mas2j --inspect nowhere:port)
set_tests_properties(inspect_rejects_a_bad_address PROPERTIES PASS_REGULAR_EXPRESSION "--inspect: not a port: port")
add_test(NAME inspect_bare_serves_on_loopback
         COMMAND ${teamd_command} ${PROJECT_SOURCE_DIR}/bench/programs/counter/counter.mas2j --threads 1 --inspect)
set_tests_properties(inspect_bare_serves_on_loopback PROPERTIES RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "teamd: inspector on http://127.0.0.1:3272/.*counted to 1000000")
