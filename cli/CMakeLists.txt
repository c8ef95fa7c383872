# The `teamd` command (its command line on CLI11: cli/command_line.cpp).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(teamd ${cli_sources})
# The teamd program is white-box: it links the libraries' private headers too.
target_link_libraries(teamd PRIVATE teamd_interpreter_internals teamd_nxt_bridge_internals teamd_inspector CLI11::CLI11)
if(TARGET teamd_teamwork)
  target_link_libraries(teamd PRIVATE teamd_teamwork_internals)
endif()
if(TARGET teamd_transport)  # several hosts through MQTT (cli/distributed.cpp)
  target_link_libraries(teamd PRIVATE teamd_transport)
  target_compile_definitions(teamd PRIVATE TEAMD_HAVE_MQTT=1)
endif()
teamd_warnings(teamd)
teamd_program(teamd)
target_include_directories(teamd PRIVATE ${PROJECT_SOURCE_DIR})
# The AgentSpeak libraries: first DATADIR/teamd beside the executable (an installed or
# relocated teamd: BINDIR/../share/teamd), else the source tree's folders (a build tree).
file(RELATIVE_PATH teamd_bin_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/teamd)
target_compile_definitions(teamd PRIVATE
  TEAMD_VERSION="${PROJECT_VERSION}"
  TEAMD_INSTALLED_LIBRARY_DIR="${teamd_bin_to_data}"
  TEAMD_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/teamwork"
  TEAMD_TESTING_DIR="${PROJECT_SOURCE_DIR}/testing")
