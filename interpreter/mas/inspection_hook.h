// What the runtime calls when an Inspection (include/teamd/inspection.h) is attached: the
// agent's turn (the inspector takes snapshots there and pauses agents), the messages sent,
// and whether a paused agent keeps the MAS from being idle. Not a public header.
#pragma once

#include <cstddef>

#include "terms/atom.h"

namespace teamd {

class Agent;

class InspectionHook {
 public:
  virtual ~InspectionHook() = default;
  // Runs the agent's turn of at most `budget` cycles in place of Agent::run, on the agent's
  // thread. False: the agent is paused; the runtime releases it without another turn until
  // something wakes it (a message, Runtime::wake).
  virtual bool run_turn(Agent& agent, std::size_t budget) = 0;
  // After a paused turn's release: whether a resume, a step or a snapshot request came
  // meanwhile (its wake-up found the agent still scheduled), so another turn is due.
  virtual bool wants_turn(const Agent& agent) = 0;
  // Any thread: one message from `sender` to `receiver` was accepted for delivery.
  virtual void message_sent(AtomId sender, AtomId receiver) = 0;
  // Any thread: some agent is paused, so the MAS must not end as idle.
  virtual bool holds_run() const = 0;
};

}  // namespace teamd
