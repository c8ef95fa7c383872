# The NXT bridge: LeJOS wire (PACKET framing, modified UTF-8), robot links, message
# profiles, the connection manager, and the fake NXT.
file(GLOB_RECURSE nxt_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER nxt_bridge_sources EXCLUDE REGEX "/(robot|tools)/")
if(nxt_bridge_sources)
  add_library(teamd_nxt_bridge STATIC ${nxt_bridge_sources})
  target_include_directories(teamd_nxt_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_nxt_bridge PUBLIC teamd_interpreter Boost::boost spdlog::spdlog Threads::Threads)
  teamd_warnings(teamd_nxt_bridge)
endif()
