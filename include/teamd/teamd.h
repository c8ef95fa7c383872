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
// exactly once, from any thread, and gives percepts through its EnvironmentHost. Terms
// (teamd/term.h) are built, read and printed through Term and its free functions.
// These headers are the whole API of teamd::interpreter, with <teamd/teamwork.h> and
// <teamd/nxt_environment.h> for the two other libraries: their other headers are private.
#pragma once

#include <teamd/action_outcome.h>
#include <teamd/atom.h>
#include <teamd/clock.h>
#include <teamd/environment.h>
#include <teamd/expected.h>
#include <teamd/internal_actions.h>
#include <teamd/mas.h>
#include <teamd/project.h>
#include <teamd/source_pos.h>
#include <teamd/term.h>
