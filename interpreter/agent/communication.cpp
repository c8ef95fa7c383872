// ProcMsg: what each performative does at the receiver (Jason's default kqml plans, run
// natively), and the answers to synchronous asks.
#include "agent/communication.h"

#include <algorithm>

#include "agent/reasoning_cycle.h"
#include "logic/unify.h"
#include "terms/plan_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// Jason takes one message a cycle and, but for a tell, achieve or signal of a literal (its
// shortcut past the kqml plans), queues it as a +!kqml_received event behind the events
// already there, its plan chosen when that event is selected: teamd's native handling of
// these waits for the same turn (a plan added meanwhile, e.g. by a goal achieved first,
// then answers it, as in Jason).
bool comm_waits_for_earlier_events(std::string_view performative) {
  return performative == "askOne" || performative == "askAll" || performative == "tellHow" ||
         performative == "untellHow" || performative == "askHow" || performative == "untell" ||
         performative == "unachieve";
}

}  // namespace

Term add_nested_source(const Term& literal, AtomId sender) {
  if (literal.is_list()) {
    std::vector<Term> items;
    for (const Term& t : list_items(literal)) items.push_back(add_nested_source(t, sender));
    return Term::list(items);
  }
  if (is_plan_term(literal)) {  // a plan's source goes on its label (Jason's Plan.addAnnot)
    std::vector<Term> parts(literal.args().begin(), literal.args().end());
    if (!(parts[0].is_atom() && parts[0].atom_id() == nolabel_atom()))
      parts[0] = add_nested_source(parts[0], sender);
    return Term::structure(literal.functor(), std::move(parts));
  }
  if (!literal.is_literal()) return literal;
  Term nested;
  Term kept;
  for (const Term* c = &literal.annots(); c->is_cons(); c = &c->tail()) {
    const Term& a = c->head();
    if (a.is_structure() && a.functor() == atoms::source) {
      nested = add_annot(nested, a);
    } else {
      kept = add_annot(kept, a);
    }
  }
  Term source = Term::structure(atoms::source, {Term::atom(sender)}, nested);
  return with_annots(literal, add_annot(kept, source));
}

Message make_reply(const Agent& agent, const Message& to, std::string_view performative,
                   Term content) {
  Message reply;
  reply.id = "mid" + std::to_string(agent.host().next_message_number());
  reply.in_reply_to = to.id;
  reply.performative = intern(performative);
  reply.sender = agent.name_atom();
  reply.receiver = to.sender;
  reply.content = std::move(content);
  return reply;
}

void send_reply(Agent& agent, const Message& reply) {
  auto sent = agent.host().send(reply);
  if (sent && *sent) return;
  agent.print("Communication error -- the " + std::string(atom_name(reply.performative)) +
              " answering " + reply.in_reply_to + " was not delivered to " +
              std::string(atom_name(reply.receiver)) + ": " +
              (sent ? std::string("its mailbox is full") : sent.error().message));
}

bool Agent::answer_ask(const std::string& message_id, const Term& answer) {
  auto it = state_.pending_asks.find(message_id);
  if (it == state_.pending_asks.end()) return false;
  PendingAsk ask = it->second;
  state_.pending_asks.erase(it);
  resume(ask.intention_id, ask.token, [answer](IntendedMeans& means) {
    const Step* step = means.current_step();
    if (!step || step->term.arity() < 4) return true;
    const std::uint32_t span = var_span(answer);
    const std::uint32_t offset = span ? means.env.allocate(span) : 0;
    return unify(step->term.arg(3), 0, answer, offset, means.env);
  });
  return true;
}

void ReasoningCycle::process_message() {
  if (state_.mailbox.empty()) return;
  Message m = std::move(state_.mailbox.front());
  state_.mailbox.pop_front();
  state_.queued_messages.fetch_sub(1, std::memory_order_relaxed);
  const std::string_view performative = atom_name(m.performative);
  if (!m.in_reply_to.empty()) {
    auto it = state_.pending_asks.find(m.in_reply_to);
    if (it != state_.pending_asks.end()) {
      const std::string_view asked = atom_name(it->second.performative);
      Term answer = m.content;
      if (performative == "untell" && asked == "askOne") {
        answer = Term::atom(atoms::false_);
      } else {
        answer = add_nested_source(answer, m.sender);
      }
      agent_.answer_ask(m.in_reply_to, answer);
      return;
    }
    if (m.in_reply_to.rfind("samid", 0) == 0) return;  // a late answer to a timed-out ask
  }
  if (comm_waits_for_earlier_events(performative) &&
      (!state_.deferred_messages.empty() || !state_.events.empty())) {
    state_.deferred_messages.push_back({state_.event_sequence, std::move(m)});
    return;
  }
  handle_performative(agent_, m);
}

void ReasoningCycle::process_deferred_messages() {
  auto& deferred = state_.deferred_messages;
  while (!deferred.empty()) {
    const std::uint64_t behind = deferred.front().behind;
    const auto& events = state_.events;
    if (std::any_of(events.begin(), events.end(),
                    [behind](const Event& e) { return e.sequence <= behind; }))
      return;
    const Message m = std::move(deferred.front().message);
    deferred.erase(deferred.begin());
    handle_performative(agent_, m);
  }
}

}  // namespace teamd
