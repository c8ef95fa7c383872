# Strict warnings for teamd's own targets (third-party headers come in as SYSTEM); errors only
# with -DTEAMD_WERROR=ON, which scripts/test and CI turn on (a user's newer compiler may warn
# about more, and must still build teamd).
option(TEAMD_WERROR "Make warnings errors (scripts/test and CI turn it on)" OFF)
function(teamd_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${TEAMD_WERROR}>:-Werror>)
endfunction()
