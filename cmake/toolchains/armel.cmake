# Cross-building for 32-bit ARM with software floating point (Debian armel, ARMv5TE: the
# EV3 brick under ev3dev) with Debian's cross compiler (scripts/cross armel).
# Debian 12's security archive carries no armel, so its :armel libraries cannot be installed
# beside the build machine's newer libc6 (Multi-Arch: same wants one version of both). teamd
# needs none of their binaries: the cross toolchain brings libc, libstdc++ and libatomic
# (/usr/arm-linux-gnueabi), Boost, spdlog, fmt, CLI11 and BlueZ are used as headers only (the
# build machine's, the same for every architecture; CMakeLists.txt falls back to the headers
# where a package's CMake files are for another architecture), and GoogleTest is built from
# Debian's googletest sources.
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
teamd_debian_cross(armel arm arm-linux-gnueabi qemu-arm -L /usr/arm-linux-gnueabi)
set(TEAMD_GTEST_SOURCE_DIR /usr/src/googletest CACHE PATH "GoogleTest built from source")
