# The AgentSpeak interpreter: terms, syntax, logic, agents, standard library, runtime.
# Sources are globbed by folder so that each stage can grow file by file.
file(GLOB_RECURSE interpreter_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(teamd_interpreter STATIC ${interpreter_sources})
target_include_directories(teamd_interpreter PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teamd_interpreter PUBLIC Boost::boost teamd_logging Threads::Threads)
teamd_warnings(teamd_interpreter)
