# The teamwork library: teamwork.asl (installed on teamd's library path) and C++ helpers.
file(GLOB_RECURSE teamwork_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(teamwork_sources)
  add_library(teamd_teamwork STATIC ${teamwork_sources})
  target_include_directories(teamd_teamwork PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_teamwork PUBLIC teamd_interpreter)
  teamd_warnings(teamd_teamwork)
endif()
