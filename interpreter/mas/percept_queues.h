// The runtime's percept path: every environment's percept changes for an agent queue here
// and reach the agent in order, batched into one task, and only while its events are few.
// Thread-safe: environments call it from any thread; delivery runs on the agent's thread.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "terms/term.h"

namespace teamd {

class Agent;

// Batching: changes queued while a delivery is pending join it, so a flood costs one task
// per agent cycle. Back-pressure: a delivery finding more than `max_events` events in the
// agent's queue waits for the next cycle, so the agent sees the latest reports at its own
// pace (as Jason perceives the current state each cycle) and its turns stay short.
// Keyed percepts ("pose"): at most one value per key; a value the agent has not taken yet
// is overwritten in the queue, so repeated reports cost a bounded queue.
class PerceptQueues {
 public:
  // Posts a task to the agent's thread; false when there is no such agent.
  using Post = std::function<bool(const std::string& agent, std::function<void(Agent&)> task)>;

  PerceptQueues(std::size_t max_events, Post post)
      : max_events_(max_events), post_(std::move(post)) {}

  void add(const std::string& agent, const Term& literal) { change(agent, true, literal, nullptr); }
  void remove(const std::string& agent, const Term& literal) {
    change(agent, false, literal, nullptr);
  }
  // The percept under `key` becomes `literal` (the previous one removed), or none.
  void set(const std::string& agent, const std::string& key, const Term& literal);
  void clear(const std::string& agent, const std::string& key);
  // Changes queued for the agent and not yet taken.
  std::size_t pending(const std::string& agent) const;
  // What is queued for the agent now is delivered at its next cycle whatever its events.
  void deliver_promptly(const std::string& agent);
  // Drops everything queued (the MAS stops: no more deliveries).
  void close();

 private:
  struct Queue {
    std::vector<std::pair<bool, Term>> changes;  // true: add
    std::map<std::string, Term> values;          // the keyed percepts, as the agent will see them
    std::map<std::string, std::size_t> pending_set;  // key -> its add in `changes`
    bool posted = false;
    bool prompt = false;  // deliver_promptly: past the back-pressure
  };
  void change(const std::string& agent, bool add, const Term& literal, const std::string* key);
  void post_delivery(const std::string& agent);
  void deliver(const std::string& agent, Agent& a);

  const std::size_t max_events_;
  Post post_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Queue> queues_;
  bool closed_ = false;
};

}  // namespace teamd
