// Printing of source positions and triggers.
#include "program/source_pos.h"

#include "program/plan.h"
#include "terms/term_print.h"

namespace teamd {

std::string to_string(const SourcePos& pos) {
  std::string out;
  if (pos.file != atoms::nil) {
    out += atom_name(pos.file);
    out += ':';
  }
  out += std::to_string(pos.line) + ":" + std::to_string(pos.column);
  return out;
}

std::string to_string(const Trigger& trigger) {
  std::string out(trigger.op == TriggerOp::add ? "+" : trigger.op == TriggerOp::remove ? "-" : "^");
  if (trigger.type == TriggerType::achieve) out += '!';
  if (trigger.type == TriggerType::test) out += '?';
  print_term(out, trigger.literal);
  return out;
}

}  // namespace teamd
