// Runs a function on a thread with a large stack. X3 parsers recurse once per nesting
// level, so deep (but allowed) input is parsed there rather than on the caller's stack.
#pragma once

#include <cstddef>
#include <functional>

namespace teamd::syntax {

// Calls `fn` on a new thread with a stack of `stack_bytes` and waits for it. Falls back
// to calling it directly when no such thread can be made. `fn` must not throw.
void run_with_large_stack(const std::function<void()>& fn, std::size_t stack_bytes);

}  // namespace teamd::syntax
