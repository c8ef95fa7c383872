// .send(Receiver, Performative, Content [, Answer | InReplyTo [, Timeout]]) and
// .broadcast(Performative, Content): Jason's message sending, synchronous asks included.
#include <boost/container/small_vector.hpp>
#include <optional>
#include <vector>

#include "agent/action_context.h"
#include "stdlib/communication/send_family.h"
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
            "Receiver '" + std::string(atom_name(m.receiver)) +
                "' does not exist! Could not send " + describe(m),
            {Term::structure(intern("agent_not_found"), {Term::atom(m.receiver)})}};
  return IaResult::fail(std::move(f));
}

// Approximate bytes of a message content (16 per node, plus string and atom-name bytes),
// counted without recursion and only up to `limit` + 1.
std::size_t content_size(const Term& content, std::size_t limit) {
  std::size_t size = 0;
  boost::container::small_vector<const Term*, 16> todo{&content};
  while (!todo.empty() && size <= limit) {
    const Term& t = *todo.back();
    todo.pop_back();
    size += 16;
    switch (t.kind()) {
      case TermKind::atom:
        size += atom_name(t.atom_id()).size();
        break;
      case TermKind::string:
        size += t.string_value().size();
        break;
      case TermKind::structure:
        size += atom_name(t.functor()).size();
        for (const Term& a : t.args()) todo.push_back(&a);
        todo.push_back(&t.annots());
        break;
      case TermKind::cons:
        todo.push_back(&t.head());
        todo.push_back(&t.tail());
        break;
      case TermKind::expr:
        for (const Term& o : t.operands()) todo.push_back(&o);
        break;
      default:
        break;
    }
  }
  return size;
}

std::optional<IaResult> too_big(const ActionContext& agent, const Term& content) {
  const std::size_t limit = agent.settings().max_message_bytes;
  if (content_size(content, limit) <= limit) return std::nullopt;
  return IaResult::fail(Failure{
      intern("message_too_big"),
      "the message content is larger than " + std::to_string(limit) + " bytes (max_message_bytes)",
      {}});
}

IaResult mailbox_full(const std::string& receivers) {
  return IaResult::fail(
      Failure{intern("mailbox_full"), "the mailbox of " + receivers + " is full", {}});
}

Expected<AtomId> receiver_name(const Term& t, const ActionContext& agent) {
  if (t.is_atom()) return t.atom_id() == atoms::self ? agent.name_atom() : t.atom_id();
  if (t.is_string()) return intern(t.string_value());
  if (t.is_structure()) return t.functor();
  return Error{"the receiver of .send must be an atom, got " + to_string(t)};
}

IaResult send(IaCall& call) {
  if (call.arity() < 3)
    return IaResult::error(".send needs at least 3 arguments", "wrong_arguments");
  ActionContext& agent = call.agent();
  const Term to = call.arg(0);
  const Term performative = call.arg(1);
  if (!performative.is_atom())
    return IaResult::error("the performative must be an atom", "wrong_arguments");
  const std::string_view perf = atom_name(performative.atom_id());
  const bool synchronous = is_ask(perf) && call.arity() >= 4;
  Message m;
  const std::uint64_t number = agent.next_message_number();
  m.id = (synchronous ? "samid" : "mid") + std::to_string(number);
  m.performative = performative.atom_id();
  m.sender = agent.name_atom();
  m.content = call.arg(2);
  if (auto failed = too_big(agent, m.content)) return std::move(*failed);
  if (!synchronous && call.arity() >= 4) {
    const Term reply_to = call.arg(3);
    if (reply_to.is_atom()) m.in_reply_to = std::string(atom_name(reply_to.atom_id()));
  }
  std::vector<Term> receivers = to.is_list() ? list_items(to) : std::vector<Term>{to};
  for (const Term& r : receivers) {
    auto name = receiver_name(r, agent);
    if (!name) return IaResult::error(name.error().message, "wrong_arguments");
    m.receiver = *name;
    auto sent = agent.send(m);
    if (!sent) return receiver_not_found(m);
    if (!*sent) return mailbox_full(std::string(atom_name(m.receiver)));
  }
  if (!synchronous) return IaResult::success();
  Intention* intention = call.intention();
  if (!intention) return IaResult::error("a synchronous ask cannot run in a formula");
  const std::uint64_t token = agent.suspend(*intention, IntentionState::waiting_message);
  agent.register_ask(m.id, PendingAsk{intention->id, token, m.performative});
  if (call.arity() >= 5) {
    const Term timeout = call.arg(4);
    if (timeout.is_number()) {
      const std::string id = m.id;
      agent.after(timeout.number_value(),
                  [id](ActionContext& a) { a.answer_ask(id, Term::atom("timeout")); });
    }
  }
  return IaResult::suspend();
}

IaResult broadcast(IaCall& call) {
  if (call.arity() != 2) return IaResult::error(".broadcast needs 2 arguments", "wrong_arguments");
  ActionContext& agent = call.agent();
  const Term performative = call.arg(0);
  if (!performative.is_atom())
    return IaResult::error("the performative must be an atom", "wrong_arguments");
  Message m;
  m.id = "mid" + std::to_string(agent.next_message_number());
  m.performative = performative.atom_id();
  m.sender = agent.name_atom();
  m.content = call.arg(1);
  if (auto failed = too_big(agent, m.content)) return std::move(*failed);
  // Every agent whose mailbox has room gets it; the step fails if any did not.
  std::string full;
  for (const AtomId receiver : agent.agent_atoms()) {
    if (receiver == agent.name_atom()) continue;
    m.receiver = receiver;
    auto sent = agent.send(m);
    if (sent && !*sent) full += (full.empty() ? "" : ", ") + std::string(atom_name(receiver));
  }
  if (!full.empty()) return mailbox_full(full);
  return IaResult::success();
}

}  // namespace

void register_send(IaRegistry& registry) {
  registry.add(".send", send);
  registry.add(".broadcast", broadcast);
}

}  // namespace teamd
