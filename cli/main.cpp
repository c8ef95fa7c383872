// The teamd command: `teamd FILE.mas2j|FILE.asl [options]` runs a MAS; `teamd check` validates.
#include <cstdio>

int main(int argc, char** argv) {
  (void)argv;
  if (argc < 2) {
    std::fputs("usage: teamd FILE.mas2j [--threads N] [--speed X]\n", stderr);
    return 2;
  }
  return 2;
}
