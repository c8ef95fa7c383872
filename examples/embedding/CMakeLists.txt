# The embedding example: a C++ program that builds and runs a MAS through <teamd/teamd.h>.
# Built with teamd's tree, or on its own against an installed teamd:
#   cmake -S examples/embedding -B build-embedding -DCMAKE_PREFIX_PATH=/usr/local
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(teamd_embedding_example LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(teamd 0.1 REQUIRED)
  add_executable(teamd_embedding_example main.cpp)
  target_link_libraries(teamd_embedding_example PRIVATE teamd::interpreter)
  return()
endif()

add_executable(teamd_embedding_example main.cpp)
target_link_libraries(teamd_embedding_example PRIVATE teamd::interpreter)
teamd_warnings(teamd_embedding_example)

if(TEAMD_TESTS)
  # teamd_program_test (tests/CMakeLists.txt): exit status 0 and the whole output (under the
  # emulator in a cross build, cmake/emulated_programs.cmake).
  teamd_program_test(embedding_example_in_code
    "^\\[lamp_user\\] Hello, embedder!\n\\[lamp_user\\] I see lamp\\(on\\)\n\\[lamp_user\\] the lamp is on\n$"
    ${teamd_emulator} $<TARGET_FILE:teamd_embedding_example>)
  teamd_program_test(embedding_example_project
    "^\\[switcher\\] Hello, switcher!\n\\[switcher\\] the lamp is off\n$"
    ${teamd_emulator} $<TARGET_FILE:teamd_embedding_example> ${CMAKE_CURRENT_SOURCE_DIR}/lamp.mas2j)
endif()
