// Messages between agents (Jason's KQML-style performatives). Immutable once sent.
#pragma once

#include <string>

#include "terms/term.h"

namespace teamd {

struct Message {
  std::string id;                    // "mid12"; synchronous asks use "samid12"
  std::string in_reply_to;           // empty unless this answers an ask
  AtomId performative = atoms::nil;  // tell, achieve, askOne ...
  AtomId sender = atoms::nil;
  AtomId receiver = atoms::nil;
  Term content;
};

}  // namespace teamd
