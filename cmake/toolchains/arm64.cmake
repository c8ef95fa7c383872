# Cross-building for 64-bit ARM (Raspberry Pi OS / Debian arm64, ARMv8) with Debian's cross
# compiler and the :arm64 multiarch packages (scripts/cross arm64).
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
teamd_debian_cross(arm64 aarch64 aarch64-linux-gnu qemu-aarch64)
