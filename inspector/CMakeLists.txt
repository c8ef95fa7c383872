# The web inspector (`teamd --inspect`, docs/inspector.md): Boost.Beast HTTP + WebSocket on
# the runtime's io_context, JSON with nlohmann-json, the page (web/) compiled in.
file(GLOB inspector_web CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
string(REPLACE ";" "|" inspector_web_list "${inspector_web}")  # one argument for the script
set(inspector_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets_data.cpp)
add_custom_command(OUTPUT ${inspector_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${inspector_assets_cpp}" "-DINPUTS=${inspector_web_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  DEPENDS ${inspector_web} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "Embedding the inspector's page" VERBATIM)
file(GLOB inspector_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(teamd_inspector STATIC ${inspector_sources} ${inspector_assets_cpp})
set_source_files_properties(${inspector_assets_cpp} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(teamd_inspector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teamd_inspector PUBLIC teamd_interpreter teamd_nxt_bridge nlohmann_json::nlohmann_json
                      Boost::boost Threads::Threads)
teamd_warnings(teamd_inspector)
