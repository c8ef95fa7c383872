# Strict warnings for teamd's own targets (third-party headers come in as SYSTEM); errors only
# with -DTEAMD_WERROR=ON, which scripts/test and CI turn on (a user's newer compiler may warn
# about more, and must still build teamd).
option(TEAMD_WERROR "Make warnings errors (scripts/test and CI turn it on)" OFF)
# gcc 12.1-12.2 (Debian 12's) warns -Wrestrict inside libstdc++'s std::string when
# `"literal" + std::string` is inlined at -O3 (GCC bug 105329, fixed in 12.3): in Release,
# check_arity's messages and more. Off for those gcc versions in Release only (the -O2 builds
# are clean and keep it), on for every other compiler.
set(teamd_gcc_restrict_bug $<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,12.3>,$<NOT:$<VERSION_LESS:$<CXX_COMPILER_VERSION>,12>>>)
function(teamd_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${TEAMD_WERROR}>:-Werror>
                                           $<${teamd_gcc_restrict_bug}:-Wno-restrict>)
endfunction()
