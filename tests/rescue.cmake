# The rescue mission (agents/rescue.mas2j) end to end with the real teamd binary against
# in-process fake NXTs. Plain CTest tests, nothing to compile: include(rescue.cmake) from
# tests/CMakeLists.txt (the teamd target must exist).
add_test(NAME rescue_fake_nxt
         COMMAND ${teamd_command} --fake-nxt --speed 20 --threads 1 --seed 1 --max-time 90
                 ${PROJECT_SOURCE_DIR}/agents/rescue.mas2j)
set_tests_properties(rescue_fake_nxt PROPERTIES
    PASS_REGULAR_EXPRESSION "RESCUE SUMMARY: 4 found, 4 attended, 4 discharged"
    FAIL_REGULAR_EXPRESSION "MISSION IMPOSSIBLE|MISSION FAILED"
    TIMEOUT 120)

# At --speed 10 and 100 too (the library's timeouts have real-time floors), and each
# patient to the nearer free doctor by bid: the only patient lies by Doctor2's start.
foreach(speed 10 100)
  add_test(NAME rescue_fake_nxt_speed_${speed}
           COMMAND ${teamd_command} --fake-nxt --speed ${speed} --threads 1 --seed 1 --max-time 90
                   ${PROJECT_SOURCE_DIR}/agents/rescue.mas2j)
  set_tests_properties(rescue_fake_nxt_speed_${speed} PROPERTIES
      PASS_REGULAR_EXPRESSION "RESCUE SUMMARY: 4 found, 4 attended, 4 discharged"
      FAIL_REGULAR_EXPRESSION "MISSION IMPOSSIBLE|MISSION FAILED|LOST"
      TIMEOUT 120)
  add_test(NAME rescue_fake_nxt_nearest_doctor_speed_${speed}
           COMMAND ${teamd_command} --fake-nxt --speed ${speed} --threads 1 --seed 1 --max-time 90
                   --arena ${PROJECT_SOURCE_DIR}/tests/teamwork/projects/rescue/near_doctor2.arena
                   ${PROJECT_SOURCE_DIR}/agents/rescue.mas2j)
  set_tests_properties(rescue_fake_nxt_nearest_doctor_speed_${speed} PROPERTIES
      PASS_REGULAR_EXPRESSION "doctor2\\] ASSIGNED injured 1 .*RESCUE SUMMARY: 1 found, 1 attended, 1 discharged"
      FAIL_REGULAR_EXPRESSION "MISSION IMPOSSIBLE|MISSION FAILED|doctor1\\] ASSIGNED"
      TIMEOUT 120)
endforeach()

# The same agents over the 2012 wire and strings (nxt_profile="legacy"): the 2012 rescuer
# program reports only Red and Navy sheets (../shared/reference/original-system.md; that
# is the robot's behaviour, not one of its listed defects), and the fake legacy rescuer is
# faithful to it, so the mission is the 3 people it can see, and it completes.
add_test(NAME rescue_fake_nxt_legacy
         COMMAND ${teamd_command} --fake-nxt --speed 20 --threads 1 --seed 1 --max-time 90
                 ${PROJECT_SOURCE_DIR}/agents/rescue_legacy.mas2j)
set_tests_properties(rescue_fake_nxt_legacy PROPERTIES
    PASS_REGULAR_EXPRESSION "RESCUE SUMMARY: 3 found, 3 attended, 3 discharged"
    FAIL_REGULAR_EXPRESSION "MISSION IMPOSSIBLE|MISSION FAILED"
    TIMEOUT 120)

# tests/mission: the same mission with the real teamd binary against three fake-nxt
# processes over loopback TCP (teamd and legacy profiles), repair with robots killed and
# restarted, fake-nxt --svg, and the robot soak (short form; scripts/soak MINUTES runs it long).
if(TARGET teamd_nxt_bridge AND TARGET fake-nxt)
  teamd_test_suite(mission_tests mission teamd_nxt_bridge_internals teamd_interpreter_internals)
  if(TARGET mission_tests)
    target_compile_definitions(mission_tests PRIVATE FAKE_NXT_BINARY="${fake_nxt_command}")
    add_dependencies(mission_tests fake-nxt)
  endif()
endif()

# The footprint budget of issue 19 (docs/embedded.md): the rescue with its three in-process
# fake NXTs peaks at no more than 5 MB (4.7 MiB) of heap, on every target (the armel board
# has 64 MB of RAM); --stats also counts the robot frames of the links.
add_test(NAME rescue_fake_nxt_stats_within_budget
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${teamd_command};--fake-nxt;--speed;20;--threads;1;--seed;1;--max-time;90;--stats;${PROJECT_SOURCE_DIR}/agents/rescue.mas2j"
                 "-DEXPECTED_REGEX=RESCUE SUMMARY: 4 found, 4 attended, 4 discharged"
                 "-DEXPECTED_STDERR_REGEX=teamd stats: peak heap ([0-3]\\.[0-9]|4\\.[0-7]) MiB, peak RSS [0-9.]+ MiB, 3 agents, [1-9][0-9]* reasoning cycles, [1-9][0-9]* messages, [1-9][0-9]* robot frames received, [1-9][0-9]* robot frames sent\n"
                 -P ${PROJECT_SOURCE_DIR}/cmake/run_and_match.cmake)
set_tests_properties(rescue_fake_nxt_stats_within_budget PROPERTIES TIMEOUT 120)

# The stripped teamd of a 32-bit ARM board (armhf, armel) is at most 4 MB.
if(TEAMD_DEBIAN_ARCH STREQUAL "armel" OR TEAMD_DEBIAN_ARCH STREQUAL "armhf")
  add_test(NAME teamd_stripped_size_within_budget
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:teamd> -DSTRIP=${CMAKE_STRIP}
                   -DMAX_BYTES=4000000 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/teamd.stripped
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_stripped_size.cmake)
endif()
