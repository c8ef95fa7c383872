# How the build and the tests run teamd and fake-nxt: the binaries themselves, or in a cross
# build (scripts/cross) through the emulator (qemu-user), so nothing needs binfmt_misc.
# Sets teamd_emulator (a list, empty natively; teamd_emulator_text, the same joined by spaces),
# teamd_command and fake_nxt_command: the binary, or a two-line script that starts the
# target's binary under the emulator, so a test binary or a script that spawns one works
# unchanged.
set(teamd_emulator "")
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  set(teamd_emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
endif()
list(JOIN teamd_emulator " " teamd_emulator_text)  # the same as one word of a command line

function(teamd_program_command var program)
  if(teamd_emulator)
    set(wrapper ${PROJECT_BINARY_DIR}/emulated/${program})
    file(GENERATE OUTPUT ${wrapper}
         CONTENT "#!/bin/sh\n# ${program} built for ${CMAKE_SYSTEM_PROCESSOR}, run by the emulator\nexec ${teamd_emulator_text} \"$<TARGET_FILE:${program}>\" \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
    set(${var} ${wrapper} PARENT_SCOPE)
  else()
    set(${var} $<TARGET_FILE:${program}> PARENT_SCOPE)
  endif()
endfunction()

teamd_program_command(teamd_command teamd)
if(TARGET fake-nxt)
  teamd_program_command(fake_nxt_command fake-nxt)
endif()
