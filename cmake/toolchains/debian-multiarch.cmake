# Shared part of the cross toolchain files: Debian's cross gcc for TRIPLET (Debian ARCH), the libraries of
# the multiarch packages in /usr/lib/TRIPLET, and tests run under qemu-user (no binfmt).
macro(teamd_debian_cross debian_arch processor triplet emulator) # [emulator options...]
  set(CMAKE_SYSTEM_NAME Linux)
  set(TEAMD_DEBIAN_ARCH ${debian_arch})  # the .deb's Architecture (cmake/package.cmake)
  set(CMAKE_SYSTEM_PROCESSOR ${processor})
  set(CMAKE_C_COMPILER ${triplet}-gcc)
  set(CMAKE_CXX_COMPILER ${triplet}-g++)
  set(CMAKE_LIBRARY_ARCHITECTURE ${triplet})
  # gcc notes on every std::vector<T> passed by value that the ARM ABI changed in gcc 7.1: all
  # of this build is one compiler, so nothing mixes the two ABIs.
  set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")
  # Only the target's libraries and packages: the build machine's would link but not run.
  set(CMAKE_FIND_ROOT_PATH /usr/${triplet} /)
  set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
  set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
  set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
  set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
  # pkg-config (libmosquitto) reads the target's .pc files only: the build machine's would
  # name its own library (-lmosquitto found for x86-64, not for the target). armel has none,
  # so there teamd is built without the MQTT transport (one host, docs/embedded.md).
  set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${triplet}/pkgconfig:/usr/share/pkgconfig)
  # The target's dynamic loader and libraries come from the :ARCH packages under / (libc6:ARCH):
  # no -L, which would take the cross toolchain's loader with the packages' libc, two glibc
  # builds that crash together. armel.cmake, with no :armel packages, points -L at the toolchain.
  set(CMAKE_CROSSCOMPILING_EMULATOR ${emulator} ${ARGN})
endmacro()
