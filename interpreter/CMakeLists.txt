# The AgentSpeak interpreter: terms, syntax, logic, agents, standard library, runtime.
# Sources are globbed by folder so that each stage can grow file by file.
file(GLOB_RECURSE interpreter_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(teamd_interpreter STATIC ${interpreter_sources})
# include/teamd/ is the public API; the folders here are the libraries' own headers, on
# the PUBLIC path only while nxt_bridge/, teamwork/, cli/ and the tests still use some
# (scripts/check-includes keeps them off agent/, logic/ and mas/).
target_include_directories(teamd_interpreter PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teamd_interpreter PUBLIC Boost::boost teamd_logging Threads::Threads)
teamd_warnings(teamd_interpreter)
