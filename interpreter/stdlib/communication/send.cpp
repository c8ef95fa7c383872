// .send(Receiver, Performative, Content [, Answer | InReplyTo [, Timeout]]) and
// .broadcast(Performative, Content): Jason's message sending, synchronous asks included.
#include "agent/agent.h"
#include "stdlib/communication/communication.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

bool is_ask(std::string_view p) { return p == "askOne" || p == "askAll" || p == "askHow"; }

std::string describe(const Message& m) {
  return "<" + m.id + "," + std::string(atom_name(m.sender)) + "," +
         std::string(atom_name(m.performative)) + "," + std::string(atom_name(m.receiver)) + "," +
         to_string(m.content) + ">";
}

IaResult receiver_not_found(const Message& m) {
  Failure f{intern("receiver_not_found"),
            "Receiver '" + std::string(atom_name(m.receiver)) + "' does not exist! Could not send " +
                describe(m),
            {Term::structure(intern("agent_not_found"), {Term::atom(m.receiver)})}};
  return IaResult::fail(std::move(f));
}

Expected<AtomId> receiver_name(const Term& t, const Agent& agent) {
  if (t.is_atom()) return t.atom_id() == atoms::self ? agent.name_atom() : t.atom_id();
  if (t.is_string()) return intern(t.string_value());
  if (t.is_structure()) return t.functor();
  return Error{"the receiver of .send must be an atom, got " + to_string(t)};
}

IaResult send(IaCall& call) {
  if (call.arity() < 3) return IaResult::error(".send needs at least 3 arguments", "wrong_arguments");
  Agent& agent = call.agent();
  const Term to = call.arg(0);
  const Term performative = call.arg(1);
  if (!performative.is_atom())
    return IaResult::error("the performative must be an atom", "wrong_arguments");
  const std::string_view perf = atom_name(performative.atom_id());
  const bool synchronous = is_ask(perf) && call.arity() >= 4;
  Message m;
  const std::uint64_t number = agent.host().next_message_number();
  m.id = (synchronous ? "samid" : "mid") + std::to_string(number);
  m.performative = performative.atom_id();
  m.sender = agent.name_atom();
  m.content = call.arg(2);
  if (!synchronous && call.arity() >= 4) {
    const Term reply_to = call.arg(3);
    if (reply_to.is_atom()) m.in_reply_to = std::string(atom_name(reply_to.atom_id()));
  }
  std::vector<Term> receivers = to.is_list() ? list_items(to) : std::vector<Term>{to};
  for (const Term& r : receivers) {
    auto name = receiver_name(r, agent);
    if (!name) return IaResult::error(name.error().message, "wrong_arguments");
    m.receiver = *name;
    auto sent = agent.host().send(m);
    if (!sent) return receiver_not_found(m);
    if (!*sent)
      return IaResult::fail(Failure{intern("mailbox_full"),
                                    "the mailbox of " + std::string(atom_name(m.receiver)) + " is full",
                                    {}});
  }
  if (!synchronous) return IaResult::success();
  Intention* intention = call.intention();
  if (!intention) return IaResult::error("a synchronous ask cannot run in a formula");
  const std::uint64_t token = agent.suspend(*intention, IntentionState::waiting_message);
  agent.register_ask(m.id, Agent::PendingAsk{intention->id, token, m.performative});
  if (call.arity() >= 5) {
    const Term timeout = call.arg(4);
    if (timeout.is_number()) {
      const std::string id = m.id;
      agent.host().after(agent, timeout.number_value(), [id](Agent& a) {
        a.answer_ask(id, Term::atom("timeout"));
      });
    }
  }
  return IaResult::suspend();
}

IaResult broadcast(IaCall& call) {
  if (call.arity() != 2) return IaResult::error(".broadcast needs 2 arguments", "wrong_arguments");
  Agent& agent = call.agent();
  const Term performative = call.arg(0);
  if (!performative.is_atom())
    return IaResult::error("the performative must be an atom", "wrong_arguments");
  Message m;
  m.id = "mid" + std::to_string(agent.host().next_message_number());
  m.performative = performative.atom_id();
  m.sender = agent.name_atom();
  m.content = call.arg(1);
  for (const std::string& name : agent.host().agent_names()) {
    if (name == agent.name()) continue;
    m.receiver = intern(name);
    agent.host().send(m);
  }
  return IaResult::success();
}

}  // namespace

void register_send(IaRegistry& registry) {
  registry.add(".send", send);
  registry.add(".broadcast", broadcast);
}

}  // namespace teamd
