# The embedding example: a C++ program that builds and runs a MAS through <teamd/teamd.h>.
add_executable(teamd_embedding_example main.cpp)
target_link_libraries(teamd_embedding_example PRIVATE teamd_interpreter)
teamd_warnings(teamd_embedding_example)

if(TEAMD_TESTS)
  # teamd_program_test (tests/CMakeLists.txt): exit status 0 and the whole output.
  teamd_program_test(embedding_example_in_code
    "^\\[lamp_user\\] Hello, embedder!\n\\[lamp_user\\] I see lamp\\(on\\)\n\\[lamp_user\\] the lamp is on\n$"
    $<TARGET_FILE:teamd_embedding_example>)
  teamd_program_test(embedding_example_project
    "^\\[switcher\\] Hello, switcher!\n\\[switcher\\] the lamp is off\n$"
    $<TARGET_FILE:teamd_embedding_example> ${CMAKE_CURRENT_SOURCE_DIR}/lamp.mas2j)
endif()
