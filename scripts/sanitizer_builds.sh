# Sourced by scripts/sanitize and scripts/fuzz: the clang sanitizer build folders, configured
# the same way by both so that scripts/fuzz reuses what scripts/sanitize asan built.
#   build-asan/ ($TEAMD_ASAN_BUILD_DIR): -DTEAMD_FUZZ=ON: address + undefined + libFuzzer's
#               coverage for everything, the tests, and the fuzz_* targets
#   build-tsan/ ($TEAMD_TSAN_BUILD_DIR): -DTEAMD_TSAN=ON
# Both -O1 -gline-tables-only, without benchmarks.
asan_dir=${TEAMD_ASAN_BUILD_DIR:-build-asan}
tsan_dir=${TEAMD_TSAN_BUILD_DIR:-build-tsan}
build_jobs=${TEAMD_BUILD_JOBS:-$(nproc)}

teamd_clang_configure() {
  local dir=$1
  shift
  # A ccache launcher from the environment is fine locally; CI has none.
  CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DTEAMD_BENCH=OFF "$@" >/dev/null
}
configure_asan_build() { teamd_clang_configure "$asan_dir" -DTEAMD_FUZZ=ON -DTEAMD_TESTS=ON; }
configure_tsan_build() { teamd_clang_configure "$tsan_dir" -DTEAMD_TSAN=ON -DTEAMD_TESTS=ON -DTEAMD_WERROR=ON; }
