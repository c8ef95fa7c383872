# The teamwork library: teamwork.asl (installed on teamd's library path) and C++ helpers.
file(GLOB_RECURSE teamwork_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(teamwork_sources)
  add_library(teamd_teamwork STATIC ${teamwork_sources})
  # Its public header is <teamd/teamwork.h>; teamwork_actions.h (the actions' algorithms) is
  # for the white-box users that link teamd_teamwork_internals (cli/, tests/).
  target_include_directories(teamd_teamwork PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_teamwork PUBLIC teamd_interpreter)
  teamd_warnings(teamd_teamwork)
  add_library(teamd_teamwork_internals INTERFACE)
  target_include_directories(teamd_teamwork_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(teamd_teamwork_internals INTERFACE teamd_teamwork)
endif()
