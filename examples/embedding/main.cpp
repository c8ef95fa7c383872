// Embedding teamd: builds a MAS in code (or loads a .mas2j given on the command line),
// registers a C++ internal action `lib.greet` and a C++ environment, and runs it.
#include <teamd/teamd.h>

#include <cstdio>
#include <memory>
#include <string>

namespace {

// A lamp the agents can switch: the action `switch(on)` / `switch(off)` succeeds and the
// acting agent perceives `lamp(State)`; any other action fails.
class LampEnvironment final : public teamd::Environment {
 public:
  void start(teamd::Runtime& runtime) override { runtime_ = &runtime; }

  void execute(const std::string& agent, const teamd::Term& action, teamd::ActionCallback done) override {
    if (action.functor() != teamd::intern("switch") || action.arity() != 1 || !action.arg(0).is_atom()) {
      done(teamd::ActionOutcome{false, "the lamp cannot " + teamd::to_string(action), {}});
      return;
    }
    const teamd::Term state = action.arg(0);
    runtime_->remove_percept(agent, teamd::Term::structure(teamd::intern("lamp"), {teamd::Term::atom("on")}));
    runtime_->remove_percept(agent, teamd::Term::structure(teamd::intern("lamp"), {teamd::Term::atom("off")}));
    runtime_->add_percept(agent, teamd::Term::structure(teamd::intern("lamp"), {state}));
    done(teamd::ActionOutcome{});
  }

 private:
  teamd::Runtime* runtime_ = nullptr;
};

// lib.greet(Name, Greeting): Greeting is the string "Hello, Name!".
teamd::IaResult greet(teamd::IaCall& call) {
  if (call.arity() != 2) return teamd::IaResult::error("lib.greet needs 2 arguments", "wrong_arguments");
  const teamd::Term name = call.arg(0);
  const std::string text = name.is_string() ? std::string(name.string_value()) : teamd::to_string(name);
  if (!call.unify_arg(1, teamd::Term::string("Hello, " + text + "!"))) return teamd::IaResult::fail();
  return teamd::IaResult::success();
}

constexpr const char* kAgent = R"asl(
!start.
+!start
   <- lib.greet("embedder", G);
      .print(G);
      switch(on);
      ?lamp(S);
      .print("the lamp is ", S);
      .stopMAS.
+lamp(S)[source(percept)] <- .print("I see lamp(", S, ")").
)asl";

}  // namespace

int main(int argc, char** argv) {
  teamd::RuntimeOptions options;
  options.threads = 1;
  options.max_time_s = 10;
  teamd::Runtime runtime(options);
  runtime.internal_actions().add("lib.greet", greet);
  runtime.register_environment("LampEnvironment", [](const teamd::Term&, teamd::Runtime&) {
    return std::make_unique<LampEnvironment>();
  });

  if (argc > 1) {
    // A project file: its `environment: LampEnvironment` picks the C++ environment.
    auto project = teamd::parse_mas2j_file(argv[1]);
    if (!project.ok()) {
      for (const auto& d : project.diagnostics) std::fprintf(stderr, "%s\n", teamd::format_diagnostic(d).c_str());
      return 2;
    }
    if (auto loaded = runtime.load(*project.value); !loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
      return 2;
    }
  } else {
    // A MAS built in code: one agent from text, the environment set directly.
    auto program = teamd::parse_agent_text(kAgent, "lamp_user.asl");
    if (!program.ok()) {
      for (const auto& d : program.diagnostics) std::fprintf(stderr, "%s\n", teamd::format_diagnostic(d).c_str());
      return 2;
    }
    if (auto added = runtime.add_agent("lamp_user", *program.value); !added) {
      std::fprintf(stderr, "%s\n", added.error().message.c_str());
      return 2;
    }
    runtime.set_environment(std::make_unique<LampEnvironment>());
  }
  return runtime.run();
}
