// What a MAS that went idle still waits for: intentions suspended on an ask's answer or a
// .wait condition that nothing can bring any more. teamd then ends with kStalledExitStatus.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/agent.h"

namespace teamd {

// The exit status of a run that ended idle with intentions still waiting (status 3 is the
// NXT bridge's "robot given up", 2 bad input, 124 --max-time).
inline constexpr int kStalledExitStatus = 5;  // 4 is the memory budget (cli/watchdog.h)

// One line per waiting intention of `agent`: "agent A, intention N, plan L (file:line):
// waits for ... at file:line:column: <step>". Empty when nothing waits. Call it only while
// the agent does not run (the MAS is idle).
std::vector<std::string> waiting_intentions(const Agent& agent);

// Idle, yet intentions wait: names each one on stderr and returns true (the run then ends
// with kStalledExitStatus; Jason would wait for ever). False, silent, when none waits.
bool report_waiting_intentions(const std::vector<std::unique_ptr<Agent>>& agents);

}  // namespace teamd
