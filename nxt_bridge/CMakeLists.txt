# The NXT bridge: LeJOS wire (PACKET framing, modified UTF-8), robot links, message
# profiles, the connection manager, and the fake NXT.
file(GLOB_RECURSE nxt_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER nxt_bridge_sources EXCLUDE REGEX "/(robot|tools)/")
if(nxt_bridge_sources)
  add_library(teamd_nxt_bridge STATIC ${nxt_bridge_sources})
  # Its public header is <teamd/nxt_environment.h>; the folders here are private to it and
  # to the white-box users that link teamd_nxt_bridge_internals (cli/, tests/, bench/, fuzz/).
  target_include_directories(teamd_nxt_bridge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_nxt_bridge PUBLIC teamd_interpreter Boost::boost teamd_logging Threads::Threads)
  teamd_warnings(teamd_nxt_bridge)
  add_library(teamd_nxt_bridge_internals INTERFACE)
  target_include_directories(teamd_nxt_bridge_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_nxt_bridge_internals INTERFACE teamd_nxt_bridge)
endif()
if(TARGET teamd_nxt_bridge)
  add_executable(fake-nxt tools/fake_nxt_main.cpp)
  target_link_libraries(fake-nxt PRIVATE teamd_nxt_bridge_internals CLI11::CLI11)
  target_compile_definitions(fake-nxt PRIVATE TEAMD_VERSION="${PROJECT_VERSION}")
  teamd_warnings(fake-nxt)
  teamd_program(fake-nxt)
endif()
