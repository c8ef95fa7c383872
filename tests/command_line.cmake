# The command lines of teamd and fake-nxt (CLI11: cli/command_line.cpp,
# nxt_bridge/tools/fake_nxt_main.cpp): --help and --version on stdout with status 0, the
# subcommands' help, `teamd FILE` as `teamd run FILE`, and bad usage as `PROGRAM: WHY` on
# stderr with status 2. include(command_line.cmake) from tests/CMakeLists.txt.
function(teamd_cli_test name rc stdout_regex stderr_regex)
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" "-DEXPECTED_RC=${rc}"
           "-DEXPECTED_REGEX=${stdout_regex}" "-DEXPECTED_STDERR_REGEX=${stderr_regex}"
           -P ${PROJECT_SOURCE_DIR}/cmake/run_and_match.cmake)
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 60)
endfunction()
set(hello ${CMAKE_CURRENT_SOURCE_DIR}/programs/cli/hello.asl)

teamd_cli_test(teamd_help 0 "Usage: teamd .*Subcommands:.*run .*check .*test " "^$" ${teamd_command} --help)
teamd_cli_test(teamd_help_all 0 "run\n.*--threads N.*--fake-nxt.*check\n.*test\n.*--timeout MS.*--junit FILE" "^$"
               ${teamd_command} --help-all)
teamd_cli_test(teamd_run_help 0 "Usage: teamd run .*FILE.*--max-memory MIB" "^$" ${teamd_command} run --help)
teamd_cli_test(teamd_test_help 0 "Usage: teamd test .*--timeout MS.*--speed X.*--verbose" "^$"
               ${teamd_command} test --help)
teamd_cli_test(teamd_version 0 "^teamd ${PROJECT_VERSION} \\(AgentSpeak library: ${PROJECT_SOURCE_DIR}/teamwork\\)\n$" "^$"
               ${teamd_command} --version)
teamd_cli_test(teamd_file_is_run 0 "^\\[hello\\] hello from hello.asl\n$" "^$" ${teamd_command} ${hello} --threads 1)
teamd_cli_test(teamd_run_file 0 "^\\[hello\\] hello from hello.asl\n$" "^$"
               ${teamd_command} run --threads=1 ${hello})
teamd_cli_test(teamd_options_before_file 0 "^\\[hello\\] hello from hello.asl\n$" "^$"
               ${teamd_command} --threads 1 --max-time 30 ${hello})
teamd_cli_test(teamd_no_arguments 2 "^$" "Usage: teamd " ${teamd_command})
teamd_cli_test(teamd_unknown_option 2 "^$" "^teamd run: .*--bogus.*\n\\(teamd run --help gives the usage\\)\n$"
               ${teamd_command} ${hello} --bogus)
teamd_cli_test(teamd_bad_number 2 "^$" "^teamd run: --threads: needs a non-negative number, got 'many'\n"
               ${teamd_command} ${hello} --threads many)
teamd_cli_test(teamd_missing_value 2 "^$" "^teamd run: .*--max-time" ${teamd_command} ${hello} --max-time)
teamd_cli_test(teamd_two_files 2 "^$" "^teamd run: .*${hello}" ${teamd_command} ${hello} ${hello})
teamd_cli_test(teamd_bad_log_level 2 "^$" "^teamd run: --log-level: .*loud" ${teamd_command} ${hello} --log-level loud)
teamd_cli_test(teamd_bad_message_faults 2 "^$" "^teamd run: --message-faults: " ${teamd_command} ${hello}
               --message-faults bogus=1)
teamd_cli_test(teamd_check_nothing 2 "^$" "^teamd check: FILE is required\n" ${teamd_command} check)
teamd_cli_test(teamd_test_bad_timeout 2 "^$" "^teamd test: --timeout: needs a positive number, got '-5'\n"
               ${teamd_command} test ${hello} --timeout=-5)
if(TARGET fake-nxt)
  teamd_cli_test(fake_nxt_help 0 "Usage: fake-nxt .*--listen URL.*--robot ROLE.*--faults SPEC" "^$"
                 ${fake_nxt_command} --help)
  teamd_cli_test(fake_nxt_version 0 "^fake-nxt \\(teamd\\) ${PROJECT_VERSION}\n$" "^$" ${fake_nxt_command} --version)
  teamd_cli_test(fake_nxt_unknown_option 2 "^$" "^fake-nxt: .*--bogus.*\n\\(fake-nxt --help gives the usage\\)\n$"
                 ${fake_nxt_command} --listen tcp://127.0.0.1:0 --robot doctor --name D --bogus)
  teamd_cli_test(fake_nxt_required 2 "^$" "^fake-nxt: --listen is required" ${fake_nxt_command} --robot doctor --name D)
  teamd_cli_test(fake_nxt_bad_role 2 "^$" "^fake-nxt: --robot must be rescuer or doctor\n"
                 ${fake_nxt_command} --listen tcp://127.0.0.1:0 --robot medic --name D)
endif()
# --stats: one line on stderr at exit, after the agents' output.
teamd_cli_test(teamd_stats 0 "^\\[hello\\] hello from hello.asl\n$"
               "teamd stats: peak heap [0-9]+\\.[0-9] MiB, peak RSS [1-9][0-9]*\\.[0-9] MiB, 1 agents, [1-9][0-9]* reasoning cycles, 0 messages\n"
               ${teamd_command} ${hello} --threads 1 --stats)
