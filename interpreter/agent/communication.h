// Inter-agent communication inside an agent: what each performative does when a message
// arrives (Jason's kqml semantics) and the helpers the .send family uses.
#pragma once

#include <string_view>

#include "agent/agent.h"

namespace teamd {

// Jason's add_nested_source: l[source(a)] received from s becomes l[source(s)[source(a)]].
Term add_nested_source(const Term& literal, AtomId sender);

// A reply to `to` (same conversation, in-reply-to set).
Message make_reply(const Agent& agent, const Message& to, std::string_view performative,
                   Term content);

// Sends a reply (an ask's answer); one that cannot be delivered (the asker's mailbox is
// full, the asker is gone) is reported on the agent's output, not dropped silently.
void send_reply(Agent& agent, const Message& reply);

// Carries out a received message that is not an answer to a pending ask.
void handle_performative(Agent& agent, const Message& message);

}  // namespace teamd

namespace teamd {
// tellHow, untellHow and askHow (plan_messages.cpp): plans as text.
void handle_plan_performative(Agent& agent, const Message& message);
}  // namespace teamd
