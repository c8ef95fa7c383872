// How an environment action ended, reported once (from any thread) to the intention that
// is waiting for it: success, or failure with Jason's error_msg and an extra annotation.
#pragma once

#include <teamd/term.h>

#include <functional>
#include <string>

namespace teamd {

struct ActionOutcome {
  bool succeeded = true;
  std::string reason;  // error_msg on failure
  Term failure_term;   // extra annotation on failure, nil when none
};

using ActionCallback = std::function<void(ActionOutcome)>;

}  // namespace teamd
