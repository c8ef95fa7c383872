# Strict warnings for teamd's own targets (third-party headers come in as SYSTEM).
function(teamd_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
