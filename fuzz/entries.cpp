// The fuzz entry points (see entries.h). Besides "does not crash, hang or leak", each checks
// the invariants its code promises: what a formatter writes, the parser reads back; what the
// decoder accepts, the encoder reproduces byte for byte.
#include "entries.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "agent/agent.h"
#include "agent/plan_text.h"
#include "program/plan_as_term.h"
#include "protocol/legacy_profile.h"
#include "protocol/teamd_profile.h"
#include "stdlib/stdlib.h"
#include "syntax/parse.h"
#include "terms/term_print.h"
#include "wire/message_codec.h"
#include "wire/mutf8.h"
#include "wire/packet.h"

namespace teamd::fuzz {
namespace {

[[noreturn]] void broken(const char* what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz invariant broken: %s: %.*s\n", what, static_cast<int>(detail.size()),
               detail.data());
  std::fflush(stderr);
  std::abort();
}
#define FUZZ_CHECK(cond, detail)        \
  do {                                  \
    if (!(cond)) broken(#cond, detail); \
  } while (0)

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A MAS of one: sends, timers and actions go nowhere (and succeed or fail at once).
class NullHost final : public AgentHost {
 public:
  void output(const Agent&, std::string_view) override {}
  Expected<bool> send(const Message&) override { return true; }
  std::vector<std::string> agent_names() const override { return {"bob", "alice"}; }
  const Clock& clock() const override { return clock_; }
  void after(Agent&, double, std::function<void(Agent&)>) override {}
  void execute_action(Agent&, const Term&, ActionCallback done) override {
    done(ActionOutcome{false, "no environment", Term()});
  }
  void stop_mas(int) override {}
  Expected<std::string> create_agent(const std::string&, const std::string&,
                                     const Agent&) override {
    return Error{"no agent creation while fuzzing"};
  }
  bool kill_agent(const std::string&) override { return false; }
  std::uint64_t next_message_number() override { return ++messages_; }

 private:
  Clock clock_;
  std::uint64_t messages_ = 0;
};

const IaRegistry& standard_library() {
  static const IaRegistry registry = [] {
    IaRegistry r;
    register_standard_library(r);
    return r;
  }();
  return registry;
}

// The receiving agent's program: beliefs, a rule and plans the messages can reach.
const AgentProgram& receiver_program() {
  static const AgentProgram program = [] {
    auto parsed = parse_agent_text(
        "b(1). b(2)[source(alice)]. c(\"s\", [1, 2]).\n"
        "r(X) :- b(X) & X > 0.\n"
        "+!g(X) <- .print(X).\n"
        "+!h <- ?b(X); +seen(X).\n"
        "+?t(X) <- X = 1.\n"
        "+b(X)[source(A)] : A \\== self <- .print(A).\n",
        "receiver.asl");
    if (!parsed.ok()) broken("receiver program does not parse");
    return *parsed.value;
  }();
  return program;
}

constexpr std::string_view performatives[] = {"tell",   "untell", "achieve", "unachieve",
                                              "askOne", "askAll", "tellHow", "untellHow",
                                              "askHow", "signal", "bogus"};

}  // namespace

void asl(const std::uint8_t* data, std::size_t size) {
  ParseOptions options;
  options.warn_singletons = true;
  auto parsed = parse_agent_text(as_text(data, size), "/nonexistent/fuzz.asl", options);
  if (parsed.ok()) {
    // Every plan of a program without errors prints as text that parses again (askHow and listings
    // rely on it).
    for (const PlanPtr& plan : parsed.value->plans) {
      const std::string text = plan_to_string(*plan);
      FUZZ_CHECK(parse_plan(text).ok(), text);
    }
  }
}

void mas2j(const std::uint8_t* data, std::size_t size) {
  (void)parse_mas2j_text(as_text(data, size), "/nonexistent/fuzz.mas2j");
}

void packet(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  // Byte 0: the peer (robot or PC limits); byte 1: how the link cuts reads.
  const std::size_t max_payload = (data[0] & 1) ? nxt::robot_max_payload : nxt::pc_max_payload;
  const std::size_t chunk = 1 + data[1] % 64;
  data += 2;
  size -= 2;
  nxt::PacketDecoder packets(max_payload);
  nxt::MessageDecoder messages(max_payload);
  std::vector<std::uint8_t> stream;
  std::vector<std::string> decoded;
  bool packets_ok = true, messages_ok = true;
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::span<const std::uint8_t> piece(data + at, std::min(chunk, size - at));
    if (packets_ok) packets_ok = packets.feed(piece, stream).ok();
    if (messages_ok) messages_ok = messages.feed(piece, decoded).ok();
  }
  FUZZ_CHECK(stream.size() <= size, "payload larger than the input");
  (void)messages.pending();
  // Each decoded message encodes to packets that decode to the same message.
  for (const std::string& m : decoded) {
    std::vector<std::uint8_t> wire;
    FUZZ_CHECK(nxt::encode_message(m, max_payload, wire).ok(), m);
    nxt::MessageDecoder again(max_payload);
    std::vector<std::string> back;
    FUZZ_CHECK(again.feed(wire, back).ok(), m);
    FUZZ_CHECK(back.size() == 1 && back[0] == m, m);
  }
}

void mutf8(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> body(data, size);
  auto text = nxt::decode_mutf8(body);
  auto utf16 = nxt::decode_mutf8_utf16(body);
  FUZZ_CHECK(text.ok() == utf16.ok(), "UTF-8 and UTF-16 decoders disagree");
  if (text.ok() && size <= nxt::max_utf_bytes) {
    // Strict decoding: what is accepted is exactly what writeUTF writes.
    std::vector<std::uint8_t> out;
    FUZZ_CHECK(nxt::write_utf(*text, out).ok(), *text);
    FUZZ_CHECK(out.size() == size + 2 && std::equal(body.begin(), body.end(), out.begin() + 2),
               *text);
    std::vector<std::uint8_t> out16;
    FUZZ_CHECK(nxt::write_utf16(*utf16, out16).ok(), *text);
    FUZZ_CHECK(out16 == out, *text);
    auto length = nxt::mutf8_length(*text);
    FUZZ_CHECK(length.ok() && *length == size, *text);
  }
  (void)nxt::read_utf(body);
  // The same bytes as (possibly invalid) UTF-8 text for the encoder side.
  const std::string_view raw = as_text(data, size);
  auto as16 = nxt::utf8_to_utf16(raw);
  if (as16.ok()) {
    auto back = nxt::utf16_to_utf8(*as16);
    FUZZ_CHECK(back.ok() && *back == raw, raw);
    std::vector<std::uint8_t> out;
    if (nxt::write_utf(raw, out).ok()) {
      auto read = nxt::read_utf(out);
      FUZZ_CHECK(read.ok() && read->has_value() && (*read)->text == raw, raw);
    }
  }
}

void teamd_profile(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = as_text(data, size);
  if (auto pc = nxt::parse_pc_message(text); pc.ok()) {
    const std::string again = nxt::format_pc_message(*pc);
    FUZZ_CHECK(nxt::parse_pc_message(again).ok(), again);
  }
  if (auto robot = nxt::parse_robot_message(text); robot.ok()) {
    if (!std::holds_alternative<nxt::LegacyDone>(*robot)) {
      const std::string again = nxt::format_robot_message(*robot);
      FUZZ_CHECK(nxt::parse_robot_message(again).ok(), again);
    }
  }
}

void legacy_profile(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = as_text(data, size);
  if (auto target = nxt::parse_legacy_target(text); target.ok()) {
    const std::string again = nxt::format_legacy_target(*target);
    FUZZ_CHECK(nxt::parse_legacy_target(again).ok(), again);
  }
  if (auto robot = nxt::parse_legacy_robot_message(text); robot.ok()) {
    if (const auto* found = std::get_if<nxt::Found>(&*robot)) {
      const std::string again = nxt::format_legacy_found(*found);
      FUZZ_CHECK(nxt::parse_legacy_robot_message(again).ok(), again);
    }
  }
}

// Records separated by 00 bytes, at most 4: [performative][content kind][content text].
// Content kind: even = the text parsed as a term (as .send contents arrive), odd = the text
// as a string (tellHow plan text), 3 mod 4 = the text parsed as a plan, sent as a plan term.
void message(const std::uint8_t* data, std::size_t size) {
  NullHost host;
  AgentSettings settings;
  settings.query_limits.max_steps = 20'000;
  settings.max_loop_iterations = 1'000;
  settings.max_intention_depth = 1'000;
  settings.max_events = 1'000;
  Agent agent("bob", host, standard_library(), settings);
  (void)agent.load(receiver_program(), "");
  std::size_t at = 0;
  for (int record = 0; record < 4 && at + 2 <= size; ++record) {
    std::size_t end = at + 2;
    while (end < size && data[end] != 0) ++end;
    const std::uint8_t perf = data[at], kind = data[at + 1];
    const std::string_view text = as_text(data + at + 2, end - at - 2);
    at = end + 1;
    Term content;
    if (kind % 2 == 0) {
      auto parsed = parse_term(text);
      if (!parsed.ok()) continue;
      content = *parsed.value;
      // What prints in source form, parses again (plan text of askHow answers). The plain
      // form is Jason's display form (strings unescaped), not meant to be read back.
      std::string printed;
      {
        const SourceForm source_form;
        printed = to_string(content);
      }
      FUZZ_CHECK(parse_term(printed).ok(), printed);
    } else if (kind % 4 == 1) {
      content = Term::string(std::string(text));
    } else {
      auto parsed = parse_plan(text);
      if (!parsed.ok()) continue;
      content = plan_to_term(**parsed.value);
    }
    if (auto plan = plan_from_term(content); plan) {
      const std::string printed = plan_to_string(**plan);
      FUZZ_CHECK(parse_plan(printed).ok(), printed);
    }
    Message m;
    m.id = "mid" + std::to_string(record + 1);
    m.performative = intern(performatives[perf % std::size(performatives)]);
    m.sender = intern("alice");
    m.receiver = agent.name_atom();
    m.content = content;
    (void)agent.post_message(std::move(m));
  }
  agent.run(200);
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"asl", asl},
      {"mas2j", mas2j},
      {"packet", packet},
      {"mutf8", mutf8},
      {"teamd_profile", teamd_profile},
      {"legacy_profile", legacy_profile},
      {"message", message},
  };
  return all;
}

}  // namespace teamd::fuzz
