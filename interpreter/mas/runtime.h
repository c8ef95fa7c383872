// The multi-agent runtime: agents scheduled on worker threads with their own run queues (an
// agent runs on one thread at a time), one clock, message routing, timers on Boost.Asio,
// environments. Thread-safe unless a method says otherwise.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/agent.h"
#include "agent/agent_host.h"
#include "mas/directory_facilitator.h"
#include "mas/environment.h"
#include "mas/message_faults.h"
#include "mas/percept_queues.h"
#include "program/mas_project.h"

namespace teamd {

class RemoteAgents;
class Transport;
class InspectionHook;

struct RuntimeOptions {
  unsigned threads = 0;        // worker threads running agents; 0: one per core
  double speed = 1.0;          // mission time runs this many times faster than real time
  double max_time_s = 0;       // 0: no limit; else stop with status 124 after this real time
  bool exit_when_idle = true;  // end (status 0) when nothing can happen any more
  std::size_t cycles_per_turn = 32;
  // Agents in the MAS, the project's and those .create_agent makes (a fork bomb, `#100000000`).
  std::size_t max_agents = 1'000'000;
  AgentSettings agent_settings;
  std::vector<std::string> library_paths;  // for include()
  // Where agent output lines go ("[agent] text"); default: stdout.
  std::function<void(std::string_view)> output;
  MessageFaultOptions message_faults;  // --message-faults (tests: set enabled and the mix)
  // Where raw text goes (.print of a verbose=0 agent, no newline added); default: stdout.
  std::function<void(std::string_view)> raw_output;
  // Back-pressure on percepts: an agent with more events than this pending takes its
  // queued percept changes a cycle later (mas/percept_queues.h).
  std::size_t max_events_for_percepts = 1000;
};

class Runtime final : public AgentHost, public EnvironmentHost {
 public:
  explicit Runtime(RuntimeOptions options = {});
  ~Runtime() override;
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // Registration, before load()/run().
  IaRegistry& internal_actions() { return actions_; }
  void register_environment(const std::string& name, EnvironmentFactory factory);
  void set_environment(std::unique_ptr<Environment> environment);

  // Creates the project's agents (parsing their sources). Errors name file:line:column.
  Expected<bool> load(const MasProject& project);
  // Adds one agent from a program (for embedding and `teamd FILE.asl`).
  // `settings` overrides RuntimeOptions::agent_settings for this agent.
  Expected<Agent*> add_agent(const std::string& name, const AgentProgram& program,
                             const std::string& url = "", const AgentSettings* settings = nullptr);
  const MasProject& project() const override { return project_; }

  // Runs until .stopMAS, stop(), idleness, --max-time or a signal; returns the exit status.
  int run();
  void stop(int exit_code) override;
  bool stopping() const { return stopping_.load(); }

  // Percepts for an agent (from an environment, any thread): a belief with
  // source(percept) added or removed, with its event. Changes reach the agent in order,
  // batched and back-pressured (mas/percept_queues.h), for every environment alike.
  void add_percept(const std::string& agent, const Term& literal) override;
  void remove_percept(const std::string& agent, const Term& literal) override;
  // The percept under `key` ("pose") becomes `literal`, replacing the previous one; a value
  // the agent has not taken yet is overwritten, so a flood of reports costs no backlog.
  void set_percept(const std::string& agent, const std::string& key, const Term& literal) override;
  void clear_percept(const std::string& agent, const std::string& key) override;
  // Percept changes queued for the agent, not yet taken.
  std::size_t pending_percepts(const std::string& agent) const override;
  void deliver_promptly(const std::string& agent) override;
  // Runs `task` on the agent's thread (any thread may call).
  bool post_to_agent(const std::string& agent, std::function<void(Agent&)> task);
  Agent* find_agent(const std::string& name);
  // Mission milliseconds, and a timer on the runtime's executor (any thread).
  void schedule_at(double mission_ms, std::function<void()> task) override;
  // The executor that runs timers, robot links and signals (run by run()'s thread), for
  // environments' asynchronous work.
  boost::asio::io_context& io_context() override;
  const MessageFaults* message_faults() const;  // null without --message-faults
  // The inspector (include/teamd/inspection.h, mas/inspection_hook.h): its hook (null: none),
  // and a turn for an agent it must see or has resumed.
  void set_inspection_hook(InspectionHook* hook);
  void wake(Agent& agent) { schedule(agent); }
  // What ran, for `teamd --stats` (exact once run() has returned): the agents there are, the
  // reasoning cycles they ran, the messages sent (one per .send, .broadcast or answer).
  // and the environment's own counters (Environment::counters).
  struct Totals {
    std::size_t agents = 0;
    std::uint64_t cycles = 0, messages = 0;
    std::vector<std::pair<std::string, std::uint64_t>> environment;
  };
  Totals totals() const;
  // Agents on other hosts (mas/remote_agents.cpp, docs/distributed.md): before run(), this
  // host joins the MAS as `host` through `transport` (which must outlive the runtime's run);
  // messages, names, .kill_agent and .stopMAS for remote agents go through it.
  Expected<bool> attach_transport(Transport& transport, const std::string& host);
  RemoteAgents* remote_agents() { return remote_.get(); }
  std::vector<std::string> local_agent_names() const;
  // Another host's directory registrations (none: it is gone); its new providers are told
  // to this host's subscribers (mas/remote_agents.cpp).
  void remote_directory(const std::string& host, DirectoryFacilitator::Entries entries);
  // .create_agent without a creator (a request from another host).
  Expected<std::string> create_agent(const std::string& name, const std::string& source);

  // ---- AgentHost ----
  void output(const Agent& agent, std::string_view line) override;
  void output_text(const Agent& agent, std::string_view text) override;
  Expected<bool> send(const Message& message) override;
  std::vector<std::string> agent_names() const override;
  std::vector<AtomId> agent_atoms() const override;
  const Clock& clock() const override { return clock_; }
  void after(Agent& agent, double delay_ms, std::function<void(Agent&)> task) override;
  void execute_action(Agent& agent, const Term& action, ActionCallback done) override;
  void stop_mas(int exit_code) override { stop_mas_after(exit_code, 0); }
  void stop_mas_after(int exit_code, double deadline_ms) override;
  void budget_exceeded(const Agent& agent,
                       AtomId error) override;  // the run ends 6 (budget_report.cpp)
  std::string project_folder() const override;
  void df_register(const std::string& agent, const std::string& service) override;
  void df_deregister(const std::string& agent, const std::string& service) override;
  std::vector<std::string> df_search(const std::string& service) const override;
  void df_subscribe(const std::string& agent, const std::string& service) override;
  Expected<std::string> create_agent(const std::string& name, const std::string& source,
                                     const Agent& creator) override;
  bool kill_agent(const std::string& name) override;
  Expected<std::string> clone_agent(const Agent& source, const std::string& name) override;
  std::uint64_t next_message_number() override { return ++message_number_; }

 private:
  struct Impl;
  Expected<Agent*> add_agent(const std::string& name, const AgentProgram& program,
                             const std::string& url, const AgentSettings* settings,
                             const std::vector<PlanPtr>& labelled_plans);
  void schedule(Agent& agent);
  void run_agent(Agent& agent);
  void activity_started();
  void activity_ended();
  void check_idle();
  void stdout_failed();  // prints why once, stops with status 1
  void tell_provider(const std::string& receiver, const std::string& provider,
                     const std::string& service);

  RuntimeOptions options_;
  Clock clock_;
  IaRegistry actions_;
  MasProject project_;
  std::map<std::string, EnvironmentFactory> environment_factories_;
  std::unique_ptr<Environment> environment_;
  mutable std::shared_mutex agents_mutex_;
  std::vector<std::unique_ptr<Agent>> agents_;  // in creation order
  std::unordered_map<AtomId, Agent*> by_name_;
  std::atomic<std::uint64_t> message_number_{0};
  std::atomic<bool> stopping_{false}, stdout_failed_{false};
  std::atomic<int> exit_code_{0};
  std::atomic<std::int64_t> activity_{
      0};  // timers + actions in flight (queued agents: the scheduler's)
  std::mutex output_mutex_;
  DirectoryFacilitator directory_;  // .df_register and the others
  PerceptQueues percepts_;          // every environment's percepts, batched
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<RemoteAgents> remote_;  // null unless attach_transport(); destroyed first
};

}  // namespace teamd
