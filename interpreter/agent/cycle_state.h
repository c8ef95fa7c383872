// What the reasoning cycle owns of an agent (Jason's circumstance: events, intentions,
// mailbox, pending asks and waits, the intended-means pool) and the inbox other threads
// post to. Agent holds one and hands it by reference to ReasoningCycle only (CycleKey);
// internal actions see parts of it through ActionContext. The agent's thread only, but
// for the inbox fields (guarded by inbox_mutex, counted by the atomics).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/event.h"
#include "agent/intention.h"
#include "agent/lazy_deque.h"
#include "agent/message.h"

namespace teamd {

class Agent;

// .wait(+Event) and .wait(Formula): re-checked after every cycle until met or timed out.
struct ConditionalWait {
  std::uint64_t intention_id = 0;
  std::uint64_t token = 0;
  std::optional<Trigger> trigger;  // wait for an event like this...
  Term formula;                    // ...or for this formula (in the top means' bindings)
  std::uint64_t after_sequence = 0;
  double started_ms = 0;
  bool elapsed_arg = false;
};

// A synchronous ask waiting for its answer.
struct PendingAsk {
  std::uint64_t intention_id = 0;
  std::uint64_t token = 0;
  AtomId performative = atoms::nil;
};

struct CycleState {
  LazyDeque<Event> events;
  LazyDeque<IntentionPtr> running;                   // round-robin queue
  std::map<std::uint64_t, IntentionPtr> intentions;  // every live intention
  LazyDeque<Message> mailbox;
  std::unordered_map<std::string, PendingAsk> pending_asks;  // by message id
  std::vector<ConditionalWait> conditional_waits;
  std::vector<Event> goal_state_events;  // queued for the beginning of the next cycle
  std::vector<Event> suspended_events;   // put aside by .suspend(G) until .resume(G)
  std::uint64_t event_sequence = 0;
  IntentionPtr current;                 // the intention whose step is executing
  IntentionPtr atomic;                  // an intention running an atomic plan
  std::uint64_t atomic_since = 0;       // the event sequence when it turned atomic
  std::uint64_t last_intention_id = 0;  // per agent (Jason's are global but never printed)
  std::uint64_t cycles_run = 0;
  bool kqml_overridden = false;  // the agent has its own +!kqml_received plans
  // Messages Jason would handle as a +!kqml_received event queued behind the events there
  // when it took them (askOne, tellHow ...): each waits until the events up to `behind`
  // have been selected (communication.cpp).
  struct DeferredMessage {
    std::uint64_t behind = 0;  // the event sequence when the message was taken
    Message message;
  };
  std::vector<DeferredMessage> deferred_messages;
  bool sleeping = false;         // +jag_sleeping was posted, no +jag_awaking yet
  bool goal_conditions = false;  // an intended means may have a goal condition (<:)

  // Posted from other threads, taken by the cycle's sense phase.
  std::mutex inbox_mutex;
  std::vector<Message> inbox_messages;
  std::vector<std::function<void(Agent&)>> inbox_tasks;
  std::atomic<std::size_t> inbox_size{0};
  std::atomic<std::size_t> queued_messages{0};  // in the inbox or the mailbox

  IntentionPtr find_intention(std::uint64_t id) const {
    auto it = intentions.find(id);
    return it == intentions.end() ? nullptr : it->second;
  }
  // A new live intention with the next id.
  IntentionPtr new_intention();
  // Intended means are recycled: a finished one keeps its buffers for the next plan, so
  // the reasoning cycle allocates nothing for them in the steady state. The pool is the
  // worker thread's, shared by the agents it runs: an agent keeps no spare means (an idle
  // agent costs nothing for it) and a ring's receiver takes the one its sender finished.
  std::unique_ptr<IntendedMeans> take_means();
  void recycle(std::unique_ptr<IntendedMeans> means);
};

// Only ReasoningCycle can make one: the key to Agent::cycle_state().
class CycleKey {
  friend class ReasoningCycle;
  CycleKey() = default;
};

}  // namespace teamd
