// One libFuzzer binary per target: compiled with -DTEAMD_FUZZ_TARGET=<name> (fuzz/CMakeLists.txt).
#include "entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teamd::fuzz::TEAMD_FUZZ_TARGET(data, size);
  return 0;
}
