# The AgentSpeak interpreter: terms, syntax, logic, agents, standard library, runtime.
# Sources are globbed by folder so that each stage can grow file by file.
file(GLOB_RECURSE interpreter_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(teamd_interpreter STATIC ${interpreter_sources})
# include/teamd/ is the public API, the only PUBLIC include path; the folders here are the
# library's own headers, PRIVATE. White-box users (cli/, tests/, bench/, fuzz/) link
# teamd_interpreter_internals as well, which adds them.
target_include_directories(teamd_interpreter PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teamd_interpreter PUBLIC Boost::boost teamd_logging Threads::Threads)
teamd_warnings(teamd_interpreter)
add_library(teamd_interpreter_internals INTERFACE)
target_include_directories(teamd_interpreter_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teamd_interpreter_internals INTERFACE teamd_interpreter)
