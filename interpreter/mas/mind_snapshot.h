// An agent's mind as plain values (include/teamd/inspection.h's MindSnapshot): beliefs,
// events, intentions and plans printed as Jason prints them. On the agent's thread only.
#pragma once

#include <teamd/inspection.h>

namespace teamd {

class Agent;

inspect::MindSnapshot take_mind_snapshot(Agent& agent, const inspect::MindRequest& request,
                                         double mission_ms);
const char* intention_state_name(int state);  // an IntentionState's name ("waiting_timer")

}  // namespace teamd
