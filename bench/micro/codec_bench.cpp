// Codec throughput: modified UTF-8 encode/decode, PACKET framing, teamd message parsing, and
// the whole inbound path (link bytes -> messages -> parsed) the bridge runs per robot.
#include <benchmark/benchmark.h>

#include "protocol/teamd_profile.h"
#include "wire/message_codec.h"
#include "wire/mutf8.h"
#include "wire/packet.h"

namespace {

using namespace teamd::nxt;

void BM_WriteUtfAscii(benchmark::State& state) {
  const std::string text = "FOUND 3 140 207 Red";
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    out.clear();
    benchmark::DoNotOptimize(write_utf(text, out));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_WriteUtfAscii);

void BM_WriteUtfMixed(benchmark::State& state) {
  const std::string text = "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 and some ascii text";
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    out.clear();
    benchmark::DoNotOptimize(write_utf(text, out));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_WriteUtfMixed);

void BM_ReadUtf(benchmark::State& state) {
  std::vector<std::uint8_t> bytes;
  (void)write_utf(std::string(static_cast<std::size_t>(state.range(0)), 'x'), bytes);
  for (auto _ : state) benchmark::DoNotOptimize(read_utf(bytes));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ReadUtf)->Arg(16)->Arg(254)->Arg(4096);

void BM_PacketFraming(benchmark::State& state) {
  const std::vector<std::uint8_t> stream(static_cast<std::size_t>(state.range(0)), 0x41);
  std::vector<std::uint8_t> link, joined;
  for (auto _ : state) {
    link.clear();
    joined.clear();
    (void)append_packets(stream, robot_max_payload, link);
    PacketDecoder decoder;
    benchmark::DoNotOptimize(decoder.feed(link, joined));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_PacketFraming)->Arg(64)->Arg(4096)->Arg(65536);

void BM_ParseRobotMessage(benchmark::State& state) {
  const std::string text = "FOUND 3 140 207 Red";
  for (auto _ : state) benchmark::DoNotOptimize(parse_robot_message(text));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ParseRobotMessage);

// A robot's typical traffic in 254-byte packets, decoded and parsed as the session does.
void BM_InboundPath(benchmark::State& state) {
  std::vector<std::uint8_t> link;
  std::int64_t count = 0;
  for (int i = 0; i < 100; ++i) {
    for (const char* m :
         {"ACK 17", "POSE 63.2 61.9 -44.8", "DONE 17", "PONG 9", "FOUND 2 170 120 Navy"}) {
      std::vector<std::uint8_t> utf;
      (void)write_utf(m, utf);
      (void)append_packets(utf, robot_max_payload, link);
      ++count;
    }
  }
  std::vector<std::string> messages;
  for (auto _ : state) {
    MessageDecoder decoder(robot_max_payload);
    messages.clear();
    (void)decoder.feed(link, messages);
    for (const auto& m : messages) benchmark::DoNotOptimize(parse_robot_message(m));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * count);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * link.size()));
}
BENCHMARK(BM_InboundPath);

}  // namespace
