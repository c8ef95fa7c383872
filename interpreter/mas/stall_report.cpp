// The waiting intentions of an idle agent, described for the user (stderr).
#include "mas/stall_report.h"

#include <cstdio>

#include "logic/bindings.h"
#include "terms/term_print.h"

namespace teamd {

namespace {

std::string where(const SourcePos& pos) {
  if (pos.line == 0) return "(no source position)";
  return to_string(pos);
}

std::string plan_position(const Plan& plan) {
  if (plan.pos.line == 0) return "";
  std::string text = plan.pos.file == atoms::nil ? "" : std::string(atom_name(plan.pos.file)) + ":";
  return " (" + text + std::to_string(plan.pos.line) + ")";
}

}  // namespace

std::vector<std::string> waiting_intentions(const Agent& agent) {
  std::vector<std::string> lines;
  if (agent.stopped()) return lines;
  for (const auto& [id, intention] : agent.intentions()) {
    const IntentionState state = intention->state;
    if (state != IntentionState::waiting_message && state != IntentionState::waiting_condition)
      continue;
    IntendedMeans* means = intention->top();
    if (!means || !means->plan) continue;
    const Step* step = means->current_step();
    std::string line =
        "agent " + agent.name() + ", intention " + std::to_string(id) + ", plan " +
        (means->plan->label.is_literal() ? std::string(atom_name(means->plan->label.functor()))
                                         : std::string("(unlabelled)")) +
        " for " +
        to_string(Trigger{means->trigger.op, means->trigger.type,
                          resolve(means->trigger.literal, 0, means->env)}) +
        plan_position(*means->plan) + ": waits for ";
    line += state == IntentionState::waiting_message ? "an answer that no agent will send"
                                                     : "an event or condition that will not come";
    if (step)
      line += ", at " + where(step->pos) + ": " + to_string(resolve(step->term, 0, means->env));
    lines.push_back(std::move(line));
  }
  return lines;
}

bool report_waiting_intentions(const std::vector<std::unique_ptr<Agent>>& agents) {
  std::vector<std::string> lines;
  for (const auto& agent : agents)
    for (std::string& line : waiting_intentions(*agent)) lines.push_back(std::move(line));
  if (lines.empty()) return false;
  std::fprintf(stderr, "teamd: nothing can happen any more, but %zu intention%s still wait%s:\n",
               lines.size(), lines.size() == 1 ? "" : "s", lines.size() == 1 ? "s" : "");
  for (const std::string& line : lines) std::fprintf(stderr, "teamd:   %s\n", line.c_str());
  return true;
}

}  // namespace teamd
