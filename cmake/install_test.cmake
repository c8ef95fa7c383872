# The staged install, end to end (CTest: install_staged_and_find_package): installs the build
# tree for PREFIX=/usr into DESTDIR=WORK/stage, then
#   1. the staged teamd names its staged library folder (--version), not the source tree's;
#   2. the staged teamd runs the installed rescue mission on fake NXTs with the staged teamwork.asl;
#   3. the staged fake-nxt and the man pages are there, and no header but include/teamd/*.h;
#   4. examples/embedding builds against the staged package with find_package(teamd) and runs.
# Usage: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -DGENERATOR=... -DCXX=...
#              [-DTOOLCHAIN_FILE=... -DEMULATOR=...] -P install_test.cmake
# In a cross build (scripts/cross) the staged programs run under EMULATOR (qemu-user) and the
# example is cross-built with TOOLCHAIN_FILE.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit status ${rc}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(toolchain_option "")
if(TOOLCHAIN_FILE)
  set(toolchain_option -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE})
endif()
file(REMOVE_RECURSE ${WORK})
set(stage ${WORK}/stage)
set(ENV{DESTDIR} ${stage})
step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix /usr)
unset(ENV{DESTDIR})
set(prefix ${stage}/usr)
foreach(file bin/teamd bin/fake-nxt share/teamd/teamwork.asl share/teamd/testing/test_assert.asl
             include/teamd/teamd.h include/teamd/mas.h include/teamd/environment.h include/teamd/term.h
             include/teamd/teamwork.h include/teamd/nxt_environment.h
             share/man/man1/teamd.1.gz share/doc/teamd/copyright)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
# The library and its CMake files in lib/, or in Debian's lib/TRIPLET/ when the build is
# configured for /usr (GNUInstallDirs: the package's Release build that CI tests, too).
foreach(file libteamd_interpreter.a cmake/teamd/teamdConfig.cmake cmake/teamd/teamdConfigVersion.cmake)
  file(GLOB found ${prefix}/lib/${file} ${prefix}/lib/*/${file})
  if(NOT found)
    message(FATAL_ERROR "not installed: lib/${file} (or lib/TRIPLET/${file})")
  endif()
endforeach()

# Only the public API is installed: no private headers beside it.
file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/include ${prefix}/include/*)
foreach(header ${installed_headers})
  if(NOT header MATCHES "^teamd/[a-z_]+\\.h$")
    message(FATAL_ERROR "installed beside the public headers: include/${header}")
  endif()
endforeach()

step("teamd --version" ${EMULATOR} ${prefix}/bin/teamd --version)
if(NOT out MATCHES "^teamd [0-9]+\\.[0-9]+\\.[0-9]+ \\(AgentSpeak library: ${prefix}/share/teamd\\)")
  message(FATAL_ERROR "the staged teamd does not use its staged library:\n${out}")
endif()

# The installed copy of the mission, so nothing but the staged library supplies teamwork.asl.
step("the staged teamd on the rescue mission"
     ${EMULATOR} ${prefix}/bin/teamd --fake-nxt --speed 20 --threads 1 --seed 1 --max-time 90
     ${prefix}/share/doc/teamd/examples/rescue/rescue.mas2j)
if(NOT out MATCHES "RESCUE SUMMARY: 4 found, 4 attended, 4 discharged")
  message(FATAL_ERROR "the rescue mission did not complete:\n${out}")
endif()
step("fake-nxt --help" ${EMULATOR} ${prefix}/bin/fake-nxt --help)

step("configure examples/embedding against the staged package"
     ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embedding -B ${WORK}/embedding -G ${GENERATOR}
     -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
     -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON ${toolchain_option})
step("build examples/embedding" ${CMAKE_COMMAND} --build ${WORK}/embedding)
step("run examples/embedding" ${EMULATOR} ${WORK}/embedding/teamd_embedding_example)
if(NOT out MATCHES "\\[lamp_user\\] the lamp is on")
  message(FATAL_ERROR "the embedding example's output:\n${out}")
endif()
message(STATUS "staged install at ${prefix}: teamd, the mission and find_package(teamd) work")
