// The reasoning cycle's state: new intentions and the pool of intended means.
#include "agent/cycle_state.h"

namespace teamd {
namespace {

// Recycled means hold no terms (recycle clears them), so the pool frees nothing that other
// thread-local or static state is needed for when the thread ends.
std::vector<std::unique_ptr<IntendedMeans>>& cycle_state_means_pool() {
  thread_local std::vector<std::unique_ptr<IntendedMeans>> pool;
  return pool;
}

}  // namespace

IntentionPtr CycleState::new_intention() {
  auto intention = std::make_shared<Intention>();
  intention->id = ++last_intention_id;
  intentions.emplace(intention->id, intention);
  return intention;
}

std::unique_ptr<IntendedMeans> CycleState::take_means() {
  auto& pool = cycle_state_means_pool();
  if (pool.empty()) return std::make_unique<IntendedMeans>();
  std::unique_ptr<IntendedMeans> means = std::move(pool.back());
  pool.pop_back();
  return means;
}

void CycleState::recycle(std::unique_ptr<IntendedMeans> means) {
  constexpr std::size_t kPoolSize = 64;
  auto& pool = cycle_state_means_pool();
  if (!means || pool.size() >= kPoolSize) return;
  means->plan.reset();
  means->trigger = Trigger{};
  means->env.undo({});
  means->env.clear_trail();
  means->cursors.clear();
  means->returns_bindings = false;
  means->return_literal.reset();
  means->handles_failure_at.reset();
  means->chosen = Term();
  pool.push_back(std::move(means));
}

}  // namespace teamd
