// Batched, back-pressured percept delivery (see percept_queues.h).
#include "mas/percept_queues.h"

#include "agent/agent.h"

namespace teamd {

void PerceptQueues::set(const std::string& agent, const std::string& key, const Term& literal) {
  change(agent, true, literal, &key);
}

void PerceptQueues::clear(const std::string& agent, const std::string& key) {
  std::unique_lock lock(mutex_);
  if (closed_) return;
  auto q = queues_.find(agent);
  if (q == queues_.end()) return;
  auto value = q->second.values.find(key);
  if (value == q->second.values.end()) return;
  const Term old = value->second;
  q->second.values.erase(value);
  q->second.pending_set.erase(key);
  lock.unlock();
  change(agent, false, old, nullptr);
}

void PerceptQueues::change(const std::string& agent, bool add, const Term& literal,
                           const std::string* key) {
  bool post = false;
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    Queue& q = queues_[agent];
    if (key) {
      auto pending = q.pending_set.find(*key);
      if (pending != q.pending_set.end()) {
        q.changes[pending->second].second = literal;  // the agent never saw the previous value
        q.values[*key] = literal;
        return;
      }
      auto value = q.values.find(*key);
      if (value != q.values.end()) q.changes.emplace_back(false, value->second);
      q.values[*key] = literal;
      q.pending_set[*key] = q.changes.size();
    }
    q.changes.emplace_back(add, literal);
    post = !std::exchange(q.posted, true);
  }
  if (post) post_delivery(agent);
}

void PerceptQueues::post_delivery(const std::string& agent) {
  if (post_(agent, [this, agent](Agent& a) { deliver(agent, a); })) return;
  std::lock_guard lock(mutex_);  // no such agent (killed): nothing will take the changes
  queues_.erase(agent);
}

void PerceptQueues::deliver_promptly(const std::string& agent) {
  std::lock_guard lock(mutex_);
  if (auto q = queues_.find(agent); q != queues_.end() && !q->second.changes.empty())
    q->second.prompt = true;
}

// On the agent's thread.
void PerceptQueues::deliver(const std::string& agent, Agent& a) {
  std::vector<std::pair<bool, Term>> changes;
  {
    std::lock_guard lock(mutex_);
    auto q = queues_.find(agent);
    if (q == queues_.end()) return;
    if (a.events().size() > max_events_ && !q->second.prompt) {
      a.post_task([this, agent](Agent& again) { deliver(agent, again); });  // next cycle
      return;
    }
    changes.swap(q->second.changes);
    q->second.pending_set.clear();
    q->second.posted = false;
    q->second.prompt = false;
  }
  const Term source = Term::structure(atoms::source, {Term::atom(atoms::percept)});
  for (const auto& [adding, literal] : changes) {
    const Term percept = with_annots(literal, add_annot(literal.annots(), source));
    if (adding) {
      a.add_belief(percept, BeliefBase::Where::back, nullptr);
    } else {
      a.remove_belief(percept, nullptr);
    }
  }
}

std::size_t PerceptQueues::pending(const std::string& agent) const {
  std::lock_guard lock(mutex_);
  auto q = queues_.find(agent);
  return q == queues_.end() ? 0 : q->second.changes.size();
}

void PerceptQueues::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  queues_.clear();
}

}  // namespace teamd
