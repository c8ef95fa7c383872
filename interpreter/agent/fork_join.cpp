// Fork/join (`|&|` waits for every branch, `|||` for the first): each branch runs as its
// own intention over a copy of the forking intended means; the forking intention waits.
#include "agent/reasoning_cycle.h"

namespace teamd {

bool ReasoningCycle::run_fork(const IntentionPtr& intention, IntendedMeans& means,
                              const Step& step) {
  auto join = std::make_shared<ForkJoin>();
  join->wait_all = step.kind == StepKind::fork_and;
  join->parent = intention;
  join->pending = step.branches.size();
  for (const Branch& branch : step.branches) {
    IntentionPtr child = state_.new_intention();
    auto copy = std::make_unique<IntendedMeans>();
    copy->plan = means.plan;
    copy->trigger = means.trigger;
    copy->env = means.env;
    copy->cursors.push_back(
        Cursor{Cursor::Kind::fork_branch, branch.body, 0, nullptr, {}, nullptr});
    child->stack.push_back(std::move(copy));
    child->fork = join;
    child->fork_depth = 1;
    join->branches.push_back(child);
    agent_.requeue(child);
  }
  agent_.suspend(*intention, IntentionState::waiting_join);
  return false;
}

namespace {

void drop_other_branches(Agent& agent, ForkJoin& join, const IntentionPtr& except) {
  for (auto& weak : join.branches) {
    IntentionPtr branch = weak.lock();
    if (branch && branch != except && branch->state != IntentionState::done)
      agent.drop_intention(branch);
  }
}

}  // namespace

void ReasoningCycle::finish_fork_branch(const IntentionPtr& branch) {
  std::shared_ptr<ForkJoin> join = branch->fork;
  branch->state = IntentionState::done;
  state_.intentions.erase(branch->id);
  if (!join || join->done) return;
  --join->pending;
  if (join->wait_all && join->pending > 0) return;
  join->done = true;
  if (!join->wait_all) drop_other_branches(agent_, *join, branch);
  IntentionPtr parent = join->parent;
  if (!parent || parent->state != IntentionState::waiting_join) return;
  if (IntendedMeans* top = parent->top()) top->advance();
  agent_.requeue(parent);
}

void ReasoningCycle::fail_fork_branch(const IntentionPtr& branch, Failure failure) {
  std::shared_ptr<ForkJoin> join = branch->fork;
  branch->state = IntentionState::done;
  state_.intentions.erase(branch->id);
  if (!join || join->done) return;
  --join->pending;
  // |||: the others may still succeed; |&| (or the last of |||) fails the fork step.
  if (!join->wait_all && join->pending > 0) return;
  join->done = true;
  drop_other_branches(agent_, *join, branch);
  IntentionPtr parent = join->parent;
  if (!parent || parent->state != IntentionState::waiting_join) return;
  parent->state = IntentionState::running;
  generate_goal_deletion(parent, std::move(failure));
}

}  // namespace teamd
