# Sanitizer builds: -DTEAMD_ASAN=ON (address + undefined) or -DTEAMD_TSAN=ON (thread).
if(TEAMD_ASAN AND TEAMD_TSAN)
  message(FATAL_ERROR "TEAMD_ASAN and TEAMD_TSAN cannot be combined")
endif()
if(TEAMD_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # gcc 12's -Wmaybe-uninitialized misfires inside <regex> under the sanitizers (and -Werror
  # then stops the build): that warning is left to the ordinary build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(TEAMD_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
