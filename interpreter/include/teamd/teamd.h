// The public API for embedding teamd in a C++ program: build or load a multi-agent system,
// register C++ internal actions and environments, run it and stop it.
//
// Usage:
//
//   #include <teamd/teamd.h>
//
//   teamd::Runtime runtime({.threads = 1});
//   runtime.internal_actions().add("lib.greet", [](teamd::IaCall& call) {
//     call.agent().print("hello from C++");
//     return teamd::IaResult::success();
//   });
//   runtime.set_environment(std::make_unique<MyEnvironment>());
//   auto program = teamd::parse_agent_text("!start. +!start <- lib.greet.", "bob.asl");
//   runtime.add_agent("bob", *program.value);          // or: runtime.load(project)
//   int status = runtime.run();                         // .stopMAS, idleness, stop(code)
//
// Runtime (mas/runtime.h) is thread-safe; internal actions run on their agent's thread;
// an Environment (mas/environment.h) reports each action's outcome exactly once, from
// any thread. Parsing (syntax/parse.h) returns values with diagnostics and never throws.
#pragma once

#include "agent/internal_action.h"
#include "mas/environment.h"
#include "mas/runtime.h"
#include "syntax/parse.h"
#include "terms/term_print.h"
