// The public API for embedding teamd in a C++ program: build or load a multi-agent system,
// register C++ internal actions and environments, give agents percepts, run it and stop it.
//
// Usage:
//
//   #include <teamd/teamd.h>
//
//   teamd::Mas mas({.threads = 1});
//   mas.internal_actions().add("lib.greet", [](teamd::ActionCall& call) {
//     call.print("hello from C++");
//     return teamd::ActionResult::success();
//   });
//   mas.set_environment(std::make_unique<MyEnvironment>());
//   mas.add_agent("bob", "!start. +!start <- lib.greet.");   // or: mas.load("x.mas2j")
//   int status = mas.run();                                   // .stopMAS, idleness, stop(code)
//
// Mas (teamd/mas.h) is thread-safe; internal actions (teamd/internal_actions.h) run on
// their agent's thread; an Environment (teamd/environment.h) reports each action's outcome
// exactly once, from any thread, and gives percepts through its EnvironmentHost.
// These headers are the whole API: the libraries' other headers are private to them.
#pragma once

#include <teamd/action_outcome.h>
#include <teamd/clock.h>
#include <teamd/environment.h>
#include <teamd/expected.h>
#include <teamd/internal_actions.h>
#include <teamd/mas.h>
#include <teamd/term.h>
