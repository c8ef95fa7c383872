// Embedding teamd: builds a MAS in code (or loads a .mas2j given on the command line),
// registers a C++ internal action `lib.greet` and a C++ environment, and runs it. Only
// the public headers, <teamd/...>.
#include <teamd/teamd.h>

#include <cstdio>
#include <memory>
#include <string>

namespace {

// A lamp the agents can switch: the action `switch(on)` / `switch(off)` succeeds and the
// acting agent perceives `lamp(State)` (one value at a time: a keyed percept); any other
// action fails.
class LampEnvironment final : public teamd::Environment {
 public:
  void start(teamd::EnvironmentHost& host) override { host_ = &host; }

  void execute(const std::string& agent, const teamd::Term& action,
               teamd::ActionCallback done) override {
    if (action.functor() != teamd::intern("switch") || action.arity() != 1 ||
        !action.arg(0).is_atom()) {
      done(teamd::ActionOutcome{false, "the lamp cannot " + teamd::to_string(action), {}});
      return;
    }
    host_->set_percept(agent, "lamp",
                       teamd::Term::structure(teamd::intern("lamp"), {action.arg(0)}));
    done(teamd::ActionOutcome{});
  }

 private:
  teamd::EnvironmentHost* host_ = nullptr;
};

// lib.greet(Name, Greeting): Greeting is the string "Hello, Name!".
teamd::ActionResult greet(teamd::ActionCall& call) {
  if (auto error = teamd::ActionResult::check_arity(call, "lib.greet", 2, 2)) return *error;
  const teamd::Term name = call.arg(0);
  const std::string text =
      name.is_string() ? std::string(name.string_value()) : teamd::to_string(name);
  return teamd::ActionResult::truth(call.unify_arg(1, teamd::Term::string("Hello, " + text + "!")));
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
  teamd::MasOptions options;
  options.threads = 1;
  options.max_time_s = 10;
  teamd::Mas mas(options);
  mas.internal_actions().add("lib.greet", greet);
  mas.register_environment("LampEnvironment", [](const teamd::Term&, teamd::EnvironmentHost&) {
    return std::make_unique<LampEnvironment>();
  });

  // A project file: its `environment: LampEnvironment` picks the C++ environment. Else a
  // MAS built in code: one agent from text, the environment set directly.
  auto loaded = argc > 1 ? mas.load(argv[1]) : mas.add_agent("lamp_user", kAgent);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 2;
  }
  if (argc <= 1) mas.set_environment(std::make_unique<LampEnvironment>());
  return mas.run();
}
