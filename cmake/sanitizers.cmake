# Sanitizer builds: -DTEAMD_ASAN=ON (address + undefined) or -DTEAMD_TSAN=ON (thread).
if(TEAMD_ASAN AND TEAMD_TSAN)
  message(FATAL_ERROR "TEAMD_ASAN and TEAMD_TSAN cannot be combined")
endif()
if(TEAMD_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # gcc 12's flow warnings misfire on sanitizer-instrumented code (<regex>: maybe-uninitialized,
  # std::string copies: restrict ...) and -Werror then stops the build: in this build they stay
  # warnings; the ordinary build keeps them errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=restrict -Wno-error=array-bounds
                        -Wno-error=stringop-overflow -Wno-error=stringop-overread)
  endif()
endif()
if(TEAMD_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  # gcc 12 warns that TSan does not model the atomic_thread_fence Boost.Asio uses
  # (-Wtsan); -Werror must not stop the build for it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=tsan)
  endif()
endif()
if((TEAMD_ASAN OR TEAMD_TSAN) AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # scripts/sanitize builds with clang. gcc's -Werror build is the one that enforces
  # warnings; clang warns about more (X3's operator mixes), which must not stop these builds.
  function(teamd_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endfunction()
endif()
