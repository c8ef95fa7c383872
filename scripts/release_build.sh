# Sourced by scripts/package and scripts/test: the Release configuration of the Debian package
# (Debian's hardening flags from dpkg-buildflags, -Werror, installed under /usr), so that CI's
# one x86-64 gcc build serves the test suite and the package alike (no second full build).
#   configure_release_build DIR [cmake options]
# The optimisation level is Debian's (-O2 -g from dpkg-buildflags, as debhelper builds with
# CMAKE_BUILD_TYPE=None): CMake's Release default would add -O3 on top, which doubled the
# build's CPU time (1,389 s against about 600 s at -O2 on CI's two cores).
configure_release_build() {
  local dir=$1
  shift
  local cxxflags ldflags
  cxxflags="$(dpkg-buildflags --get CXXFLAGS) $(dpkg-buildflags --get CPPFLAGS)"
  ldflags="$(dpkg-buildflags --get LDFLAGS)"
  CXXFLAGS="$cxxflags" LDFLAGS="$ldflags" \
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-DNDEBUG \
    -DCMAKE_INSTALL_PREFIX=/usr \
    -DTEAMD_WERROR=ON "$@" >/dev/null
}
