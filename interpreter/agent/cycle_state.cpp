// The reasoning cycle's state: new intentions and the pool of intended means.
#include "agent/cycle_state.h"

namespace teamd {

IntentionPtr CycleState::new_intention() {
  auto intention = std::make_shared<Intention>();
  intention->id = ++last_intention_id;
  intentions.emplace(intention->id, intention);
  return intention;
}

std::unique_ptr<IntendedMeans> CycleState::take_means() {
  if (means_pool_.empty()) return std::make_unique<IntendedMeans>();
  std::unique_ptr<IntendedMeans> means = std::move(means_pool_.back());
  means_pool_.pop_back();
  return means;
}

void CycleState::recycle(std::unique_ptr<IntendedMeans> means) {
  constexpr std::size_t kPoolSize = 64;
  if (!means || means_pool_.size() >= kPoolSize) return;
  means->plan.reset();
  means->trigger = Trigger{};
  means->env.undo({});
  means->env.clear_trail();
  means->cursors.clear();
  means->returns_bindings = false;
  means->return_literal.reset();
  means->handles_failure_at.reset();
  means->chosen = Term();
  means_pool_.push_back(std::move(means));
}

}  // namespace teamd
