# teamd: an AgentSpeak (Jason dialect) BDI runtime with teamwork primitives and
# a LEGO NXT bridge. One library target per top-level folder, plus the binaries.
cmake_minimum_required(VERSION 3.25)
project(teamd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TEAMD_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TEAMD_TSAN "Build with ThreadSanitizer" OFF)
option(TEAMD_TESTS "Build the test suite" ON)
option(TEAMD_BENCH "Build the micro-benchmarks" ON)
option(TEAMD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies address + undefined sanitizers)" OFF)
option(TEAMD_STATIC_RUNTIME "Link libstdc++ and libgcc into teamd and fake-nxt (startup without the C++ runtime's relocations); never under a sanitizer" ON)
option(TEAMD_UNITY_BUILD "Compile each target's sources in batches of 16 (a unity build): half the CPU of a full build; OFF makes rebuilding after a one-file change quicker" ON)
if(TEAMD_UNITY_BUILD)
  # Every header and template is compiled once per batch instead of once per file. Names in
  # anonymous namespaces must be unique within a target for this (the CI build checks it).
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
if(TEAMD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TEAMD_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # gcc's -Werror build is the one that enforces warnings; clang warns about more (X3's
  # operator mixes), which must not stop a fuzz build.
  function(teamd_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endfunction()
endif()

find_package(Threads REQUIRED)
# 64-bit atomics are library calls on ARMv5 (armel: the EV3 brick), answered by libatomic.
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#include <atomic>
#include <cstdint>
std::atomic<std::uint64_t> counter;
int main() { return static_cast<int>(counter.fetch_add(1)); }" TEAMD_ATOMICS_WITHOUT_LIBATOMIC)
find_package(Boost 1.74 REQUIRED)
# spdlog and fmt are used header-only (below): where their CMake packages are not there for
# the target (a cross build for armel, cmake/toolchains/armel.cmake), their headers do.
find_package(spdlog QUIET)
find_package(fmt QUIET)
if(NOT spdlog_FOUND)
  find_path(TEAMD_SPDLOG_INCLUDE_DIR spdlog/spdlog.h REQUIRED)
  add_library(spdlog::spdlog_header_only INTERFACE IMPORTED)
  set_target_properties(spdlog::spdlog_header_only PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES ${TEAMD_SPDLOG_INCLUDE_DIR})
endif()
if(NOT fmt_FOUND)
  find_path(TEAMD_FMT_INCLUDE_DIR fmt/format.h REQUIRED)
  add_library(fmt::fmt-header-only INTERFACE IMPORTED)
  set_target_properties(fmt::fmt-header-only PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${TEAMD_FMT_INCLUDE_DIR}
                        INTERFACE_COMPILE_DEFINITIONS FMT_HEADER_ONLY=1)
endif()
find_package(CLI11 2.1 REQUIRED)  # the command lines of teamd and fake-nxt (Debian: libcli11-dev)
find_package(nlohmann_json 3 REQUIRED)  # the web inspector's JSON (Debian: nlohmann-json3-dev)
include(GNUInstallDirs)

# spdlog and fmt compiled into the programs, not loaded as shared libraries: their loading
# and relocation were most of a 3-agent MAS's start-up, and with them gone libstdc++ can be
# linked statically too (the shared spdlog would drag the shared libstdc++ back in).
add_library(teamd_logging INTERFACE)
target_compile_definitions(teamd_logging INTERFACE SPDLOG_FMT_EXTERNAL)
target_include_directories(teamd_logging SYSTEM INTERFACE
  $<TARGET_PROPERTY:spdlog::spdlog_header_only,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(teamd_logging INTERFACE fmt::fmt-header-only Threads::Threads
                      $<$<NOT:$<BOOL:${TEAMD_ATOMICS_WITHOUT_LIBATOMIC}>>:atomic>)

# The programs users run: the C++ runtime linked in when TEAMD_STATIC_RUNTIME allows it.
function(teamd_program target)
  if(TEAMD_STATIC_RUNTIME AND NOT TEAMD_ASAN AND NOT TEAMD_TSAN AND NOT TEAMD_FUZZ)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()

add_subdirectory(interpreter)
add_subdirectory(nxt_bridge)
add_subdirectory(teamwork)
add_subdirectory(transport)  # teamd_transport: MQTT between hosts (when libmosquitto is there)
add_subdirectory(inspector)  # teamd --inspect
add_subdirectory(cli)
include(cmake/emulated_programs.cmake)  # teamd_command, fake_nxt_command (qemu-user when cross-built)
# The names find_package(teamd) gives the libraries (cmake/install.cmake), in the build tree too.
add_library(teamd::interpreter ALIAS teamd_interpreter)

if(TEAMD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TEAMD_TESTS)
  enable_testing()
  find_package(GTest QUIET)
  if(NOT GTest_FOUND AND TEAMD_GTEST_SOURCE_DIR)
    # A target without Debian's GoogleTest libraries (armel: cmake/toolchains/armel.cmake)
    # builds them from Debian's googletest sources.
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${TEAMD_GTEST_SOURCE_DIR} ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
    foreach(library gtest gtest_main gmock)  # googletest 1.11 on names them itself
      if(NOT TARGET GTest::${library})
        add_library(GTest::${library} ALIAS ${library})
      endif()
    endforeach()
  elseif(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found (Debian: libgtest-dev libgmock-dev), or -DTEAMD_TESTS=OFF")
  endif()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

add_subdirectory(examples/embedding)

if(TEAMD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)  # the micro-benchmarks only with Google Benchmark
endif()

include(cmake/install.cmake)  # cmake --install, find_package(teamd), the man pages
include(cmake/package.cmake)  # cpack: the Debian package
