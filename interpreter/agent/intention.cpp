// Cursor movement in intended means; what a waiting intention waits on.
#include "agent/intention.h"

#include <cmath>

#include "logic/bindings.h"

namespace teamd {

void IntendedMeans::close_finished_blocks() {
  while (cursors.size() > 1 && cursors.back().kind == Cursor::Kind::branch &&
         cursors.back().index >= cursors.back().body->size())
    cursors.pop_back();
}

const Step* IntendedMeans::current_step() {
  close_finished_blocks();
  if (cursors.empty()) return nullptr;
  Cursor& top = cursors.back();
  if (top.index < top.body->size()) return &(*top.body)[top.index];
  if (top.kind == Cursor::Kind::while_loop || top.kind == Cursor::Kind::for_loop)
    return top.control;
  return nullptr;
}

void IntendedMeans::advance() {
  close_finished_blocks();
  if (cursors.empty()) return;
  Cursor& top = cursors.back();
  if (top.index < top.body->size()) ++top.index;
  close_finished_blocks();
}

bool IntendedMeans::at_last_step() {
  close_finished_blocks();
  if (cursors.empty()) return false;
  const Cursor& top = cursors.back();
  if (top.kind != Cursor::Kind::plan && top.kind != Cursor::Kind::branch) return false;
  if (top.index + 1 != top.body->size()) return false;
  // Enclosing blocks were moved past the step that opened the inner one: none may have
  // steps left, and none may be a loop (it would run again).
  for (std::size_t i = 0; i + 1 < cursors.size(); ++i) {
    const Cursor& c = cursors[i];
    if (c.kind != Cursor::Kind::plan && c.kind != Cursor::Kind::branch) return false;
    if (c.index < c.body->size()) return false;
  }
  return true;
}

bool Intention::atomic() const {
  for (const auto& im : stack)
    if (im->plan && im->plan->atomic) return true;
  return false;
}

Term wait_reason(const Intention& intention) {
  if (intention.stack.empty()) return Term();
  IntendedMeans& top = *intention.stack.back();
  const Step* step = top.current_step();
  if (!step) return Term();
  Term why = resolve(step->term, 0, top.env);
  // Jason names a timed .wait wait(IntentionId)[time(Ms)], Ms as the whole milliseconds it
  // waits (a long).
  if (intention.state == IntentionState::waiting_timer && why.arity() == 1 &&
      why.arg(0).is_number())
    why = with_annots(
        Term::structure(intern("wait"), {Term::number(static_cast<double>(intention.id))}),
        Term::list({Term::structure(intern("time"),
                                    {Term::number(std::trunc(why.arg(0).number_value()))})}));
  return why;
}

}  // namespace teamd
