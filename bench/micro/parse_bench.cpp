// Parser throughput on a generated agent file (beliefs, rules, plans with contexts,
// control statements and arithmetic), reported in bytes per second.
#include <benchmark/benchmark.h>

#include <string>

#include "syntax/parse.h"

namespace {

std::string generated_agent(std::size_t target_bytes) {
  std::string text;
  for (int i = 0; text.size() < target_bytes; ++i) {
    const std::string n = std::to_string(i);
    text += "price(item" + n + ", " + std::to_string(i % 97) + ")[source(market), day(mon)].\n";
    text += "cheap(X) :- price(X, P) & P < 10.\n";
    text += "@buy" + n + "[atomic]\n+!buy(item" + n + ", Max) : price(item" + n +
            ", P) & P <= Max & not bought(item" + n + ")\n";
    text += "   <- .print(\"buying item" + n + " for \", P);\n";
    text +=
        "      if (P > 50) { !haggle(item" + n + ", P * 0.9) } else { +bought(item" + n + ") };\n";
    text += "      for (.member(Y, [1, 2, 3])) { -+last(Y + 1 - 2 * Y) };\n";
    text += "      // a comment\n      ?stock(item" + n + ", S); S2 = S - 1; -+stock(item" + n +
            ", S2).\n";
  }
  return text;
}

void BM_ParseAgentText(benchmark::State& state) {
  const std::string text = generated_agent(static_cast<std::size_t>(state.range(0)));
  teamd::ParseOptions options;
  options.warn_singletons = false;
  for (auto _ : state) {
    auto result = teamd::parse_agent_text(text, "bench.asl", options);
    if (!result.ok()) state.SkipWithError("parse failed");
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
// Real time: large inputs are parsed on a worker thread with a big stack, whose CPU
// time the default (main-thread CPU) measurement would miss.
BENCHMARK(BM_ParseAgentText)
    ->Arg(1 << 16)
    ->Arg(4 << 20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ParseTerm(benchmark::State& state) {
  const std::string text = "msg(value(10), [a, b, c | T], \"text\", f(X, Y + 1 * 2))[source(w1)]";
  for (auto _ : state) benchmark::DoNotOptimize(teamd::parse_term(text));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseTerm);

}  // namespace

BENCHMARK_MAIN();
