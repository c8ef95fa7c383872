// The runtime: agents run bounded turns of cycles on the Scheduler's workers; timers on the
// scaled clock, robot sockets and signals on a Boost.Asio io_context run by the calling
// thread; routing, idleness and --max-time.
#include "mas/runtime.h"

#include <atomic>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "mas/budget_report.h"
#include "mas/inspection_hook.h"
#include "mas/message_faults.h"
#include "mas/project_check.h"
#include "mas/remote_agents.h"
#include "mas/scheduler.h"
#include "mas/stall_report.h"
#include "stdlib/stdlib.h"
#include "syntax/diagnostics.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {

namespace asio = boost::asio;

namespace {
unsigned worker_count(unsigned threads) {
  return threads ? threads : std::max(1u, std::thread::hardware_concurrency());
}
}  // namespace

struct Runtime::Impl {
  Impl(Runtime& runtime, unsigned threads)
      : scheduler(
            worker_count(threads), [&runtime](Agent* agent) { runtime.run_agent(*agent); },
            [&runtime] { runtime.check_idle(); },
            [this](std::function<void()> turn) { asio::post(io, std::move(turn)); }) {}
  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  Scheduler<Agent*> scheduler;
  std::unique_ptr<MessageFaults> faults;  // --message-faults: delay, reorder, duplicate, drop
  BudgetReport budgets;                   // intentions dropped by a per-agent budget, unhandled
  std::atomic<InspectionHook*> inspection{nullptr};  // --inspect (mas/inspection.cpp)
};

Runtime::Runtime(RuntimeOptions options)
    : options_(std::move(options)),
      clock_(options_.speed),
      percepts_(options_.max_events_for_percepts,
                [this](const std::string& agent, std::function<void(Agent&)> task) {
                  return post_to_agent(agent, std::move(task));
                }),
      impl_(std::make_unique<Impl>(*this, options_.threads)) {
  register_standard_library(actions_);
  if (options_.message_faults.enabled)
    impl_->faults = std::make_unique<MessageFaults>(options_.message_faults);
  if (!options_.output) {
    // A stdout that cannot be written (a closed pipe, /dev/full) stops the MAS with status 1
    // and one message, instead of SIGPIPE's silent death (141) or a success status.
    options_.output = [this](std::string_view line) {
      std::fwrite(line.data(), 1, line.size(), stdout);
      std::fputc('\n', stdout);
      if (std::ferror(stdout)) stdout_failed();
    };
  }
}

Runtime::~Runtime() {
  if (remote_) remote_->stop(exit_code_.load());  // no message from other hosts from here on
  // The environment's robot sessions and timers live on the io_context: they go first,
  // while it still exists; then the io_context (and the handlers it still holds).
  if (environment_) environment_->stop();
  environment_.reset();
  impl_.reset();
  std::fflush(stdout);
}

void Runtime::register_environment(const std::string& name, EnvironmentFactory factory) {
  environment_factories_[name] = std::move(factory);
}

void Runtime::set_environment(std::unique_ptr<Environment> environment) {
  environment_ = std::move(environment);
}

asio::io_context& Runtime::io_context() { return impl_->io; }

const MessageFaults* Runtime::message_faults() const { return impl_->faults.get(); }

void Runtime::set_inspection_hook(InspectionHook* hook) {
  impl_->inspection.store(hook, std::memory_order_release);
}

namespace {

// Jason's beliefs= and goals= options: a string of comma-separated literals.
std::vector<Term> option_literals(const AgentDecl& decl, const std::string& key) {
  auto it = decl.options.find(key);
  if (it == decl.options.end()) return {};
  const Term& value = it->second;
  if (!value.is_string()) return {value};
  auto parsed = parse_term("[" + std::string(value.string_value()) + "]");
  if (!parsed.ok()) return {};
  return list_items(*parsed.value);
}

// An agent's limits and plan trust from its .mas2j options, e.g.
//   bob [plans_from="none"];  w [trusted_plan_sources="boss,w1", max_loop_iterations=1000];
// plans_from is "all" (the default), "none", or the names of the agents whose plans are
// accepted; trusted_plan_sources is the same as a list of names.
Expected<AgentSettings> agent_settings(const AgentDecl& decl, AgentSettings settings) {
  auto text = [](const Term& v) {
    return v.is_string() ? std::string(v.string_value())
           : v.is_atom() ? std::string(atom_name(v.atom_id()))
                         : to_string(v);
  };
  auto names = [](const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
      std::size_t comma = list.find(',', start);
      if (comma == std::string::npos) comma = list.size();
      std::string name = list.substr(start, comma - start);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (!name.empty()) out.push_back(name);
      start = comma + 1;
    }
    return out;
  };
  for (const auto& [key, value] : decl.options) {
    if (key == "verbose" &&
        value.is_number()) {  // 0: .print writes raw text (Jason's WARNING level)
      settings.verbose = static_cast<int>(value.number_value());
      continue;
    }
    if (key == "tro") {  // Jason's: tail-recursion optimisation unless tro="true"
      settings.tail_recursion = text(value) == "true";
      continue;
    }
    if (key == "plans_from" || key == "trusted_plan_sources") {
      const std::string v = text(value);
      settings.trust_plans_from_others = v == "all";
      settings.trusted_plan_sources =
          (v == "all" || v == "none") ? std::vector<std::string>{} : names(v);
      continue;
    }
    std::size_t* limit = key == "max_loop_iterations"   ? &settings.max_loop_iterations
                         : key == "max_mailbox"         ? &settings.max_mailbox
                         : key == "max_events"          ? &settings.max_events
                         : key == "max_message_bytes"   ? &settings.max_message_bytes
                         : key == "max_intention_depth" ? &settings.max_intention_depth
                         : key == "max_intentions"      ? &settings.max_intentions
                         : key == "max_string_bytes"    ? &settings.max_string_bytes
                         : key == "max_list_length"     ? &settings.max_list_length
                         : key == "max_term_size"       ? &settings.max_term_size
                                                        : nullptr;
    const bool query = key == "max_query_steps" || key == "max_query_size";
    if (!limit && !query) continue;  // Jason's own options, and free ones
    if (!value.is_number() || value.number_value() < 1 || value.number_value() > 1e15 ||
        value.number_value() !=
            static_cast<double>(static_cast<std::uint64_t>(value.number_value())))
      return Error{to_string(decl.pos) + ": agent " + decl.name + ": option " + key +
                   " needs a positive integer, got " + to_string(value)};
    const auto n = static_cast<std::uint64_t>(value.number_value());
    if (limit) *limit = static_cast<std::size_t>(n);
    if (key == "max_query_steps") settings.query_limits.max_steps = n;
    if (key == "max_query_size") settings.query_limits.max_size = n;
  }
  return settings;
}

}  // namespace

Expected<bool> Runtime::load(const MasProject& project) {
  // Budgets and name clashes first, before anything is parsed or created.
  for (const Diagnostic& d : check_project(project, options_.max_agents)) {
    if (d.severity == Diagnostic::Severity::error) return Error{format_diagnostic(d)};
    std::fprintf(stderr, "teamd: %s\n", format_diagnostic(d).c_str());
  }
  project_ = project;
  const std::filesystem::path project_dir = std::filesystem::path(project.file).parent_path();
  ParseOptions parse_options;
  // Includes are searched along the aslSourcePath too (as `teamd check` does, and Jason).
  parse_options.library_paths = project.asl_source_paths;
  for (const std::string& dir : options_.library_paths) parse_options.library_paths.push_back(dir);
  parse_options.warn_singletons = false;
  std::map<std::string, AgentProgram> programs;
  for (const AgentDecl& decl : project.agents) {
    if (!programs.count(decl.source_file)) {
      auto parsed = parse_agent_file(decl.source_file, parse_options);
      if (!parsed.ok()) return Error{format_errors(parsed.diagnostics)};
      programs.emplace(decl.source_file, std::move(*parsed.value));
    }
    AgentProgram program = programs.at(decl.source_file);
    for (const Term& b : option_literals(decl, "beliefs"))
      program.beliefs.push_back(Clause{b, Term::atom(atoms::true_), 0, decl.pos});
    for (const Term& g : option_literals(decl, "goals"))
      program.goals.push_back(InitialGoal{g, 0, decl.pos});
    std::error_code ec;
    std::string relative = std::filesystem::relative(decl.source_file, project_dir, ec).string();
    if (ec || relative.empty()) relative = decl.source_file;
    const std::string url = "file:" + relative;
    auto settings = agent_settings(decl, options_.agent_settings);
    if (!settings) return settings.error();
    // Parsed once per file and labelled once per declaration: every instance shares the
    // immutable plans (100,000 agents of one file hold one copy of its program).
    auto plans = Agent::labelled_plans(program, url);
    if (!plans) return Error{"agent " + decl.name + ": " + plans.error().message};
    const int count = decl.numbered ? decl.instances : 1;
    for (int i = 1; i <= count; ++i) {
      const std::string name = decl.numbered ? decl.name + std::to_string(i) : decl.name;
      auto added = add_agent(name, program, url, &*settings, *plans);
      if (!added) return added.error();
    }
  }
  if (!project.environment.is_nil() && !environment_) {
    const std::string env_name(atom_name(project.environment.functor()));
    auto it = environment_factories_.find(env_name);
    if (it == environment_factories_.end()) {
      // Jason's own environment classes are Java: without a C++ one the agents have none.
      std::fprintf(stderr, "teamd: no C++ environment named %s; agents act without one\n",
                   env_name.c_str());
    } else {
      environment_ = it->second(project.environment, *this);
    }
  }
  return true;
}

void Runtime::activity_started() { activity_.fetch_add(1, std::memory_order_seq_cst); }

// Idle: no timer or action in flight and no agent queued or running. The two halves are
// checked from both sides (here when activity ends, in check_idle() when the last worker
// parks), each after publishing its own, so the last one to finish sees the other's.
void Runtime::activity_ended() {
  if (activity_.fetch_sub(1, std::memory_order_seq_cst) != 1) return;
  if (options_.exit_when_idle && impl_->scheduler.quiescent()) check_idle();
}

void Runtime::check_idle() {
  if (!options_.exit_when_idle || activity_.load(std::memory_order_seq_cst) != 0) return;
  if (environment_ && environment_->busy()) return;
  if (stopping_) return;
  if (InspectionHook* hook = impl_->inspection.load(std::memory_order_acquire);
      hook && hook->holds_run())
    return;
  bool waiting = false;
  {
    std::shared_lock lock(agents_mutex_);
    waiting = report_waiting_intentions(agents_);
  }
  stop(waiting ? kStalledExitStatus : 0);
}

void Runtime::schedule(Agent& agent) {
  if (agent.scheduled().exchange(true, std::memory_order_acq_rel)) return;
  // A robot's event or a timer with every worker parked: its turn runs on this thread (see
  // Scheduler::push_from_host) instead of a worker's wake-up and the epoll interrupt back.
  if (impl_->io.get_executor().running_in_this_thread())
    impl_->scheduler.push_from_host(&agent);
  else
    impl_->scheduler.push(&agent);
}

void Runtime::run_agent(Agent& agent) {
  if (stopping_ || agent.stopped()) {
    agent.scheduled().store(false, std::memory_order_release);
    return;
  }
  if (InspectionHook* hook = impl_->inspection.load(std::memory_order_acquire)) [[unlikely]] {
    if (!hook->run_turn(agent, options_.cycles_per_turn)) {  // paused: no turn until woken
      agent.scheduled().exchange(false, std::memory_order_acq_rel);
      if (hook->wants_turn(agent) && !agent.scheduled().exchange(true, std::memory_order_acq_rel))
        impl_->scheduler.push(&agent);
      return;
    }
  } else {
    agent.run(options_.cycles_per_turn);
  }
  // Still its owner: more of its own work (events, intentions, the mailbox) means another
  // turn, at the back of this worker's queue.
  if (!agent.stopped() && agent.has_work()) {
    impl_->scheduler.push(&agent);
    return;
  }
  // Released: from here only the inbox may be looked at. A sender that found the flag
  // still set did not schedule; the exchange reads its write (acquire), so its message
  // or task is seen here.
  agent.scheduled().exchange(false, std::memory_order_acq_rel);
  if (!stopping_ && agent.inbox_pending() &&
      !agent.scheduled().exchange(true, std::memory_order_acq_rel))
    impl_->scheduler.push(&agent);
}

int Runtime::run() {
  // SIGHUP (the terminal went away) stops the MAS the same orderly way, robots halted; SIGPIPE
  // is ignored by the command (a closed stdout is a write error, see stdout_failed()).
  asio::signal_set signals(impl_->io, SIGINT, SIGTERM, SIGHUP);
  signals.async_wait([this](const boost::system::error_code& ec, int signal) {
    if (ec) return;
    if (signal == SIGHUP) std::fprintf(stderr, "teamd: SIGHUP received, stopping\n");
    stop(signal == SIGINT ? 130 : signal == SIGHUP ? 129 : 143);
  });
  asio::steady_timer deadline(impl_->io);
  if (options_.max_time_s > 0) {
    deadline.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options_.max_time_s)));
    deadline.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      std::fprintf(stderr, "teamd: --max-time of %g s reached, stopping\n", options_.max_time_s);
      stop(124);
    });
  }
  if (environment_) environment_->start(*this);
  {
    std::shared_lock lock(agents_mutex_);
    if (agents_.empty() && options_.exit_when_idle) {
      lock.unlock();
      stop(0);
    }
    for (auto& agent : agents_) schedule(*agent);
  }
  // The agents on the workers; timers, sockets and signals on this thread.
  impl_->scheduler.start();
  impl_->io.run();
  impl_->scheduler.join();
  signals.cancel();
  if (environment_) environment_->stop();
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) stdout_failed();
  const int status = exit_code_.load() == 0 && stdout_failed_ ? 1 : exit_code_.load();
  // A budget that ended an intention unhandled: one line per agent, and status 6 for a run
  // that would end 0 (a MAS budget's or a signal's status stays).
  for (const std::string& line : impl_->budgets.lines()) std::fprintf(stderr, "%s\n", line.c_str());
  return status == 0 && !impl_->budgets.empty() ? budget_exit_status : status;
}

void Runtime::budget_exceeded(const Agent& agent, AtomId error) {
  impl_->budgets.record(agent.name(), error);
}

void Runtime::stdout_failed() {
  if (stdout_failed_.exchange(true)) return;
  const int error = errno;
  std::fprintf(stderr, "teamd: cannot write to stdout: %s; stopping\n", std::strerror(error));
  stop(1);
}

void Runtime::stop(int exit_code) {
  if (stopping_.exchange(true)) return;
  exit_code_ = exit_code;
  percepts_.close();
  impl_->work.reset();
  impl_->io.stop();
  impl_->scheduler.stop();
}

Agent* Runtime::find_agent(const std::string& name) {
  std::shared_lock lock(agents_mutex_);
  auto it = by_name_.find(intern(name));
  return it == by_name_.end() ? nullptr : it->second;
}

bool Runtime::post_to_agent(const std::string& name, std::function<void(Agent&)> task) {
  Agent* agent = find_agent(name);
  if (!agent) return false;
  agent->post_task(std::move(task));
  schedule(*agent);
  return true;
}

void Runtime::add_percept(const std::string& agent, const Term& literal) {
  percepts_.add(agent, literal);
}
void Runtime::remove_percept(const std::string& agent, const Term& literal) {
  percepts_.remove(agent, literal);
}
void Runtime::set_percept(const std::string& agent, const std::string& key, const Term& literal) {
  percepts_.set(agent, key, literal);
}
void Runtime::clear_percept(const std::string& agent, const std::string& key) {
  percepts_.clear(agent, key);
}
void Runtime::deliver_promptly(const std::string& agent) { percepts_.deliver_promptly(agent); }
std::size_t Runtime::pending_percepts(const std::string& agent) const {
  return percepts_.pending(agent);
}

void Runtime::schedule_at(double mission_ms, std::function<void()> task) {
  activity_started();
  auto timer = std::make_shared<asio::steady_timer>(impl_->io, clock_.real_deadline(mission_ms));
  timer->async_wait([this, timer, task = std::move(task)](const boost::system::error_code& ec) {
    if (!ec && !stopping_) task();
    activity_ended();
  });
}

std::string Runtime::project_folder() const {
  return std::filesystem::path(project_.file).parent_path().string();
}

// The directory facilitator's messages come from "df", as Jason's DF agent sends them.
void Runtime::df_register(const std::string& agent, const std::string& service) {
  for (const std::string& subscriber : directory_.add(agent, service))
    tell_provider(subscriber, agent, service);
}
void Runtime::df_deregister(const std::string& agent, const std::string& service) {
  directory_.remove(agent, service);
}
std::vector<std::string> Runtime::df_search(const std::string& service) const {
  return directory_.providers(service);
}
void Runtime::df_subscribe(const std::string& agent, const std::string& service) {
  for (const std::string& provider : directory_.subscribe(agent, service))
    tell_provider(agent, provider, service);
}
void Runtime::tell_provider(const std::string& receiver, const std::string& provider,
                            const std::string& service) {
  Message m;
  m.id = "mid" + std::to_string(next_message_number());
  m.performative = intern("tell");
  m.sender = intern("df");
  m.receiver = intern(receiver);
  m.content =
      Term::structure(intern("provider"), {Term::atom(intern(provider)), Term::string(service)});
  (void)send(m);
}

void Runtime::stop_mas_after(int exit_code, double deadline_ms) {
  if (remote_) remote_->stop_others(exit_code, deadline_ms, "");  // every host ends with it
  if (deadline_ms <= 0) {
    stop(exit_code);
    return;
  }
  const Term event = Term::structure(intern("jag_shutting_down"), {Term::number(deadline_ms)});
  for (const std::string& name : agent_names())
    post_to_agent(name, [event](Agent& a) {
      a.add_external_event(Trigger{TriggerOp::add, TriggerType::belief, event});
    });
  schedule_at(clock_.now_ms() + deadline_ms, [this, exit_code] { stop(exit_code); });
}

void Runtime::output_text(const Agent&, std::string_view text) {
  std::lock_guard lock(output_mutex_);
  if (options_.raw_output) {
    options_.raw_output(text);
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
}

void Runtime::output(const Agent& agent, std::string_view line) {
  std::string text = "[" + agent.name() + "] ";
  text += line;
  std::lock_guard lock(output_mutex_);
  options_.output(text);
}

Expected<bool> Runtime::send(const Message& message) {
  Agent* receiver = nullptr;
  {
    std::shared_lock lock(agents_mutex_);
    auto it = by_name_.find(message.receiver);
    if (it != by_name_.end()) receiver = it->second;
  }
  if (!receiver && remote_) return remote_->send(message);  // an agent on another host
  if (!receiver || receiver->stopped())
    return Error{"no agent " + std::string(atom_name(message.receiver))};
  if (InspectionHook* hook = impl_->inspection.load(std::memory_order_acquire)) [[unlikely]]
    hook->message_sent(message.sender, message.receiver);
  if (impl_->faults) {  // each copy delivered later (or never); the sender is told it was sent
    for (const double real_ms : impl_->faults->deliveries(message)) {
      schedule_at(clock_.now_ms() + real_ms * clock_.speed(), [this, message] {
        Agent* r = nullptr;
        {
          std::shared_lock lock(agents_mutex_);
          if (auto it = by_name_.find(message.receiver); it != by_name_.end()) r = it->second;
        }
        if (r && !r->stopped() && r->post_message(message)) schedule(*r);
      });
    }
    return true;
  }
  if (!receiver->post_message(message)) return false;
  schedule(*receiver);
  return true;
}

Runtime::Totals Runtime::totals() const {
  Totals totals;
  std::shared_lock lock(agents_mutex_);
  totals.agents = agents_.size();
  for (const auto& agent : agents_) totals.cycles += agent->cycles_run();
  totals.messages = message_number_.load(std::memory_order_relaxed);  // one number per message
  if (environment_) totals.environment = environment_->counters();
  return totals;
}

std::vector<AtomId> Runtime::agent_atoms() const {
  std::shared_lock lock(agents_mutex_);
  std::vector<AtomId> atoms;
  atoms.reserve(agents_.size());
  for (const auto& agent : agents_)
    if (!agent->stopped()) atoms.push_back(agent->name_atom());
  lock.unlock();
  if (remote_)
    for (const AtomId a : remote_->atoms()) atoms.push_back(a);
  return atoms;
}

std::vector<std::string> Runtime::agent_names() const {
  std::shared_lock lock(agents_mutex_);
  std::vector<std::string> names;
  for (const auto& agent : agents_)
    if (!agent->stopped()) names.push_back(agent->name());
  lock.unlock();
  if (remote_)
    for (std::string& n : remote_->names()) names.push_back(std::move(n));
  return names;
}

void Runtime::after(Agent& agent, double delay_ms, std::function<void(Agent&)> task) {
  activity_started();
  auto timer = std::make_shared<asio::steady_timer>(impl_->io, clock_.real_duration(delay_ms));
  timer->async_wait(
      [this, timer, &agent, task = std::move(task)](const boost::system::error_code& ec) {
        if (!ec && !stopping_) {
          agent.post_task(task);
          schedule(agent);
        }
        activity_ended();
      });
}

void Runtime::execute_action(Agent& agent, const Term& action, ActionCallback done) {
  if (!environment_) {
    done(ActionOutcome{false, "no environment to execute " + to_string(action), Term()});
    schedule(agent);
    return;
  }
  activity_started();
  // Exactly once, also when execute() throws (a bug in the environment): then only this
  // action fails, with the exception's text, instead of the exception ending the MAS.
  auto called = std::make_shared<std::atomic<bool>>(false);
  ActionCallback finish = [this, &agent, called, done = std::move(done)](ActionOutcome outcome) {
    if (called->exchange(true)) return;
    done(std::move(outcome));
    schedule(agent);
    activity_ended();
  };
  try {
    environment_->execute(agent.name(), action, finish);
  } catch (const std::exception& e) {
    finish(ActionOutcome{
        false, "the environment failed to execute " + to_string(action) + ": " + e.what(), Term()});
  }
}

}  // namespace teamd
