# `cpack` in a build folder: teamd_VERSION_ARCH.deb of what cmake --install puts (the
# programs, their man pages, the AgentSpeak libraries, the embedding kit), its Depends from
# dpkg-shlibdeps. scripts/package builds it in Release and checks it with lintian; the tags
# teamd accepts are in cmake/debian/lintian-overrides, each with why.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME teamd)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the teamd authors")
# The project has no maintainer address yet: the placeholder's lintian errors are overridden
# (cmake/debian/lintian-overrides); a real one given here needs no override.
set(TEAMD_MAINTAINER "teamd maintainers <teamd@localhost.localdomain>" CACHE STRING
    "The Debian package's Maintainer (and its changelog's signature)")
set(CPACK_PACKAGE_CONTACT "${TEAMD_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "AgentSpeak BDI runtime for robot teams, with a LEGO NXT bridge")
# The extended description: CPack indents each line and writes an empty line as " .".
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "teamd runs multi-agent systems written in AgentSpeak (the Jason 3.x dialect):
an interpreter with the teamwork primitives of cooperative problem solving
(recognition, team formation, joint plan execution, repair) and a bridge to
LEGO NXT robots running LeJOS NXJ.

The package has the teamd command (run, check and test agents), fake-nxt (a
simulated NXT for tests and demos), the teamwork AgentSpeak library, and the
headers, static libraries and CMake files to embed the runtime in a C++
program (find_package(teamd)).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # teamd_0.1.0_amd64.deb
# A cross build packages for its target (the toolchain files set TEAMD_DEBIAN_ARCH); CPack's
# default asks dpkg for the build machine's architecture.
if(CMAKE_CROSSCOMPILING AND TEAMD_DEBIAN_ARCH)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${TEAMD_DEBIAN_ARCH})
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libboost-dev, libspdlog-dev, libfmt-dev, cmake, g++")  # to embed
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://localhost.localdomain/teamd")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# Debian's documentation files: the copyright, a changelog, the lintian overrides.
string(TIMESTAMP teamd_changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog @ONLY)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/debian/changelog.gz
  COMMAND gzip -9nc ${PROJECT_BINARY_DIR}/debian/changelog > ${PROJECT_BINARY_DIR}/debian/changelog.gz
  DEPENDS ${PROJECT_BINARY_DIR}/debian/changelog)
add_custom_target(debian_changelog ALL DEPENDS ${PROJECT_BINARY_DIR}/debian/changelog.gz)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright ${PROJECT_BINARY_DIR}/debian/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/debian/lintian-overrides teamd_overrides REGEX "^[^#]")
if(teamd_overrides)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/lintian-overrides
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME teamd)
endif()
include(CPack)
