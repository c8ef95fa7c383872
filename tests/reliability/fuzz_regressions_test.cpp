// Every input the fuzzers ever broke (fuzz/regressions/<target>/) fed again to the same entry
// function (fuzz/entries.cpp), and the seed corpora too: each must return normally. A broken
// invariant aborts the test binary, which ctest reports as a failure of that test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "entries.h"

namespace teamd {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of fuzz/<kind>/<target>/ (dotfiles aside), fed one by one.
int replay(const std::string& kind, const fuzz::Target& target) {
  const fs::path dir = fs::path(TEAMD_SOURCE_DIR) / "fuzz" / kind / std::string(target.name);
  int fed = 0;
  if (!fs::is_directory(dir)) return fed;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename().string().starts_with(".")) continue;
    SCOPED_TRACE(entry.path().string());
    const std::vector<std::uint8_t> bytes = read_bytes(entry.path());
    target.entry(bytes.data(), bytes.size());
    ++fed;
  }
  return fed;
}

class FuzzInputs : public ::testing::TestWithParam<fuzz::Target> {};

TEST_P(FuzzInputs, regressions_return_normally) { replay("regressions", GetParam()); }

TEST_P(FuzzInputs, seeds_return_normally) {
  EXPECT_GT(replay("corpus", GetParam()), 0) << "every target has a seed corpus";
}

TEST_P(FuzzInputs, empty_and_tiny_inputs_return_normally) {
  const std::uint8_t bytes[] = {0, 0, 0, 0xFF, 0xC0, 0x80};
  for (std::size_t n = 0; n <= sizeof bytes; ++n) GetParam().entry(bytes, n);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, ::testing::ValuesIn(fuzz::targets()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace teamd
