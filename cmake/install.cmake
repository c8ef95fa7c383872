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

# The headers: include/teamd/ is the API (<teamd/teamd.h> and what it includes); the
# libraries' own headers, by folder, go under include/teamd/internal for what the public
# ones still include (terms/, until Term moves to include/teamd) and for the libraries'
# exported targets, not to be included directly.
set(teamd_internal_includes ${CMAKE_INSTALL_INCLUDEDIR}/teamd/internal)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
foreach(folder interpreter nxt_bridge teamwork)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${teamd_internal_includes}
          FILES_MATCHING PATTERN "*.h" PATTERN "robot" EXCLUDE PATTERN "tools" EXCLUDE)
endforeach()

# The libraries' include folders are source folders in the build tree and the installed
# ones in an installed package.
set(teamd_exported teamd_interpreter teamd_logging)
foreach(target teamd_nxt_bridge teamd_teamwork)
  if(TARGET ${target})
    list(APPEND teamd_exported ${target})
  endif()
endforeach()
foreach(target ${teamd_exported})
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(both "")
  foreach(dir ${dirs})
    if(dir MATCHES "^\\$<")
      list(APPEND both "${dir}")  # spdlog's headers, wherever they are
    else()
      list(APPEND both "$<BUILD_INTERFACE:${dir}>")
    endif()
  endforeach()
  if(NOT target STREQUAL teamd_logging)
    list(APPEND both "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>" "$<INSTALL_INTERFACE:${teamd_internal_includes}>")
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
