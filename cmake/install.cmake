# `cmake --install`: the programs, the AgentSpeak libraries under DATADIR/teamd (where the
# installed teamd looks, relative to itself: cli/library_path.cpp), the man pages, the
# headers, the static libraries and teamdConfig.cmake for find_package(teamd).
include(CMakePackageConfigHelpers)

install(TARGETS teamd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET fake-nxt)
  install(TARGETS fake-nxt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
file(GLOB teamd_asl_libraries ${PROJECT_SOURCE_DIR}/teamwork/*.asl)
install(FILES ${teamd_asl_libraries} DESTINATION ${CMAKE_INSTALL_DATADIR}/teamd)
# The rescue mission, to run on fake NXTs: teamd --fake-nxt DOCDIR/examples/rescue/rescue.mas2j
install(DIRECTORY ${PROJECT_SOURCE_DIR}/agents/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/rescue)
file(GLOB teamd_asl_testing ${PROJECT_SOURCE_DIR}/testing/*.asl)
install(FILES ${teamd_asl_testing} DESTINATION ${CMAKE_INSTALL_DATADIR}/teamd/testing)

# The headers: include/teamd/ is the whole API (<teamd/teamd.h> and what it includes, plus
# <teamd/teamwork.h> and <teamd/nxt_environment.h> of those libraries); the libraries' own
# headers are private to them (their *_internals targets) and not installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

# The libraries' one public include folder is include/ in the build tree and the installed
# one in an installed package (teamd_nxt_bridge and teamd_teamwork get it from
# teamd_interpreter).
set(teamd_exported teamd_interpreter teamd_logging)
foreach(target teamd_nxt_bridge teamd_teamwork)
  if(TARGET ${target})
    list(APPEND teamd_exported ${target})
  endif()
endforeach()
foreach(target ${teamd_exported})
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(both "")
  if(dirs)
    foreach(dir ${dirs})
      if(dir MATCHES "^\\$<")
        list(APPEND both "${dir}")  # spdlog's headers, wherever they are
      else()
        list(APPEND both "$<BUILD_INTERFACE:${dir}>")
      endif()
    endforeach()
  endif()
  if(target STREQUAL teamd_interpreter)
    list(APPEND both "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  endif()
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${both}")
  string(REPLACE "teamd_" "" export_name ${target})
  set_property(TARGET ${target} PROPERTY EXPORT_NAME ${export_name})
endforeach()
install(TARGETS ${teamd_exported} EXPORT teamdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(teamd_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/teamd)
install(EXPORT teamdTargets NAMESPACE teamd:: DESTINATION ${teamd_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/teamdConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/teamdConfig.cmake INSTALL_DESTINATION ${teamd_cmake_dir} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/teamdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/teamdConfig.cmake ${PROJECT_BINARY_DIR}/teamdConfigVersion.cmake
        DESTINATION ${teamd_cmake_dir})

# Man pages from the programs' --help (help2man), compressed as Debian wants them.
find_program(HELP2MAN help2man)
if(HELP2MAN AND NOT TEAMD_FUZZ)
  set(teamd_man_pages "")
  foreach(program teamd fake-nxt)
    if(NOT TARGET ${program})
      continue()
    endif()
    if(program STREQUAL teamd)
      set(summary "run AgentSpeak multi-agent systems, check and test them")
      set(help_option --help-all)
    else()
      set(summary "a simulated LEGO NXT robot for teamd")
      set(help_option --help)
    endif()
    string(REPLACE "-" "_" program_command ${program}_command)  # teamd_command, fake_nxt_command
    set(page ${PROJECT_BINARY_DIR}/man/${program}.1.gz)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
      COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1 --help-option=${help_option}
              --version-string=${PROJECT_VERSION}
              --name=${summary} --output=${PROJECT_BINARY_DIR}/man/${program}.1 ${${program_command}}
      COMMAND gzip -9nf ${PROJECT_BINARY_DIR}/man/${program}.1
      DEPENDS ${program}
      COMMENT "Generating the man page of ${program} from its --help")
    list(APPEND teamd_man_pages ${page})
  endforeach()
  add_custom_target(man_pages ALL DEPENDS ${teamd_man_pages})
  install(FILES ${teamd_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
