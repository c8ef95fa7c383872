# Cross-building for 32-bit ARM with hardware floating point (Raspberry Pi OS armhf, ARMv7),
# with Debian's cross compiler and the :armhf multiarch packages (scripts/cross armhf).
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
teamd_debian_cross(armhf arm arm-linux-gnueabihf qemu-arm)
