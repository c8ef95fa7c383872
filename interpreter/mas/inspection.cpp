// The inspector's side of the runtime (include/teamd/inspection.h): counters per agent,
// mind snapshots taken in the agent's turn, the history ring, and pause / step / resume.
#include <teamd/inspection.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <unordered_map>

#include "agent/agent.h"
#include "mas/inspection_hook.h"
#include "mas/mind_snapshot.h"
#include "mas/runtime.h"

namespace teamd {

// Not in an anonymous namespace: Inspection::Impl (external linkage) holds them.
namespace inspection_detail {

enum class InspectedState : std::uint8_t { running, waiting, idle, stopped };

struct InspectedAgent {
  explicit InspectedAgent(std::string n) : name(std::move(n)) {}
  std::string name;
  std::atomic<std::uint64_t> cycles{0}, messages_in{0}, messages_out{0};
  std::atomic<std::size_t> events{0}, intentions{0}, mailbox{0};
  std::atomic<InspectedState> state{InspectedState::idle};
  std::atomic<bool> paused{false}, watched{false}, has_requests{false};
  std::atomic<int> steps{0};
  mutable std::mutex mutex;  // requests and history
  struct Request {
    inspect::MindRequest request;
    std::function<void(inspect::MindSnapshot)> done;
  };
  std::vector<Request> requests;
  std::deque<inspect::MindSnapshot> history;
};

}  // namespace inspection_detail

using inspection_detail::InspectedAgent;
using inspection_detail::InspectedState;

struct Inspection::Impl final : InspectionHook {
  Impl(Runtime& r, Options o) : runtime(r), options(o) {}

  Runtime& runtime;
  Options options;
  std::atomic<bool> paused_all{false};
  std::atomic<int> paused_agents{0};
  mutable std::mutex mutex;  // agents
  std::map<AtomId, std::unique_ptr<InspectedAgent>> agents;

  // Per thread, the records already looked up (records are never removed): the hot paths,
  // a turn and a message, take no lock. Tagged with the Impl's serial, not its address.
  struct RecordCache {
    std::uint64_t owner = 0;
    std::unordered_map<AtomId, InspectedAgent*> records;
  };
  static inline std::atomic<std::uint64_t> serials{0};
  const std::uint64_t serial = ++serials;

  InspectedAgent& record(AtomId name) {
    thread_local RecordCache cache;
    if (cache.owner != serial) {
      cache.owner = serial;
      cache.records.clear();
    }
    if (auto it = cache.records.find(name); it != cache.records.end()) return *it->second;
    InspectedAgent& r = record_locked(name);
    cache.records.emplace(name, &r);
    return r;
  }
  InspectedAgent& record_locked(AtomId name) {
    std::lock_guard lock(mutex);
    auto& slot = agents[name];
    if (!slot) slot = std::make_unique<InspectedAgent>(std::string(atom_name(name)));
    return *slot;
  }
  InspectedAgent* find(AtomId name) const {
    std::lock_guard lock(mutex);
    auto it = agents.find(name);
    return it == agents.end() ? nullptr : it->second.get();
  }
  std::vector<InspectedAgent*> all() const {
    std::lock_guard lock(mutex);
    std::vector<InspectedAgent*> out;
    for (const auto& [atom, agent] : agents) out.push_back(agent.get());
    return out;
  }
  bool paused(const InspectedAgent& r) const {
    return paused_all.load(std::memory_order_acquire) || r.paused.load(std::memory_order_acquire);
  }

  void serve_requests(InspectedAgent& r, Agent& agent) {
    if (!r.has_requests.load(std::memory_order_acquire)) return;
    std::vector<InspectedAgent::Request> requests;
    {
      std::lock_guard lock(r.mutex);
      requests.swap(r.requests);
      r.has_requests.store(false, std::memory_order_release);
    }
    for (auto& request : requests)
      request.done(take_mind_snapshot(agent, request.request, runtime.clock().now_ms()));
  }

  void after_cycle(InspectedAgent& r, Agent& agent) {
    if (!r.watched.load(std::memory_order_acquire)) return;
    inspect::MindSnapshot mind = take_mind_snapshot(agent, {}, runtime.clock().now_ms());
    std::lock_guard lock(r.mutex);
    r.history.push_back(std::move(mind));
    while (r.history.size() > std::max<std::size_t>(1, options.history)) r.history.pop_front();
  }

  void publish(InspectedAgent& r, Agent& agent) {
    r.cycles.store(agent.cycles_run(), std::memory_order_relaxed);
    r.events.store(agent.events().size(), std::memory_order_relaxed);
    r.intentions.store(agent.intentions().size(), std::memory_order_relaxed);
    r.mailbox.store(agent.queued_messages(), std::memory_order_relaxed);
    const InspectedState state = agent.stopped()               ? InspectedState::stopped
                                 : agent.has_work()            ? InspectedState::running
                                 : !agent.intentions().empty() ? InspectedState::waiting
                                                               : InspectedState::idle;
    r.state.store(state, std::memory_order_relaxed);
  }

  // Cycles one at a time while someone watches the history, else as one turn.
  void run_cycles(InspectedAgent& r, Agent& agent, std::size_t budget) {
    if (!r.watched.load(std::memory_order_acquire)) {
      agent.run(budget);
      return;
    }
    for (std::size_t i = 0; i < budget && !agent.stopped() && agent.has_work() && !paused(r); ++i) {
      agent.run(1);
      after_cycle(r, agent);
      serve_requests(r, agent);
    }
  }

  bool run_turn(Agent& agent, std::size_t budget) override {
    InspectedAgent& r = record(agent.name_atom());
    serve_requests(r, agent);
    if (paused(r)) {
      for (int steps = r.steps.exchange(0); steps > 0 && !agent.stopped() && agent.has_work();
           --steps) {
        agent.run(1);
        after_cycle(r, agent);
      }
      publish(r, agent);
      serve_requests(r, agent);
      return false;
    }
    run_cycles(r, agent, budget);
    publish(r, agent);
    serve_requests(r, agent);
    return true;
  }

  bool wants_turn(const Agent& agent) override {
    InspectedAgent& r = record(agent.name_atom());
    return !paused(r) || r.steps.load() > 0 || r.has_requests.load();
  }

  void message_sent(AtomId sender, AtomId receiver) override {
    record(sender).messages_out.fetch_add(1, std::memory_order_relaxed);
    record(receiver).messages_in.fetch_add(1, std::memory_order_relaxed);
  }

  bool holds_run() const override {
    return paused_all.load(std::memory_order_acquire) ||
           paused_agents.load(std::memory_order_acquire) > 0;
  }

  void wake(const std::string& name) {
    if (Agent* agent = runtime.find_agent(name)) runtime.wake(*agent);
  }
  void wake_all() {
    for (const std::string& name : runtime.agent_names()) wake(name);
  }
};

Inspection::Inspection(Runtime& runtime) : Inspection(runtime, Options{}) {}

Inspection::Inspection(Runtime& runtime, Options options)
    : impl_(std::make_unique<Impl>(runtime, options)) {
  for (const std::string& name : runtime.agent_names()) impl_->record(intern(name));
  runtime.set_inspection_hook(impl_.get());
}

Inspection::~Inspection() { impl_->runtime.set_inspection_hook(nullptr); }

inspect::MasSnapshot Inspection::mas() const {
  inspect::MasSnapshot mas;
  mas.mission_ms = impl_->runtime.clock().now_ms();
  mas.paused = impl_->paused_all.load();
  mas.stopping = impl_->runtime.stopping();
  for (const std::string& name : impl_->runtime.agent_names()) impl_->record(intern(name));
  for (const InspectedAgent* r : impl_->all()) {
    inspect::AgentSummary a;
    a.name = r->name;
    a.cycles = r->cycles.load(std::memory_order_relaxed);
    a.events = r->events.load(std::memory_order_relaxed);
    a.intentions = r->intentions.load(std::memory_order_relaxed);
    a.mailbox = r->mailbox.load(std::memory_order_relaxed);
    a.messages_in = r->messages_in.load(std::memory_order_relaxed);
    a.messages_out = r->messages_out.load(std::memory_order_relaxed);
    a.paused = impl_->paused(*r);
    static constexpr const char* names[] = {"running", "waiting", "idle", "stopped"};
    a.state = names[static_cast<int>(r->state.load(std::memory_order_relaxed))];
    if (a.paused && a.state != std::string("stopped")) a.state = "paused";
    mas.agents.push_back(std::move(a));
  }
  std::sort(mas.agents.begin(), mas.agents.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  return mas;
}

std::vector<std::string> Inspection::agent_names() const { return impl_->runtime.agent_names(); }
double Inspection::mission_ms() const { return impl_->runtime.clock().now_ms(); }
bool Inspection::stopping() const { return impl_->runtime.stopping(); }
boost::asio::io_context& Inspection::io_context() { return impl_->runtime.io_context(); }

bool Inspection::request_mind(const std::string& name, inspect::MindRequest request,
                              std::function<void(inspect::MindSnapshot)> done) {
  Agent* agent = impl_->runtime.find_agent(name);
  if (!agent) return false;
  InspectedAgent& r = impl_->record(agent->name_atom());
  {
    std::lock_guard lock(r.mutex);
    r.requests.push_back({request, std::move(done)});
    r.has_requests.store(true, std::memory_order_release);
  }
  impl_->runtime.wake(*agent);
  return true;
}

void Inspection::watch(const std::string& name, bool on) {
  InspectedAgent& r = impl_->record(intern(name));
  r.watched.store(on, std::memory_order_release);
  if (!on) {
    std::lock_guard lock(r.mutex);
    r.history.clear();
  }
}

std::vector<inspect::MindSnapshot> Inspection::history(const std::string& name) const {
  const InspectedAgent* r = impl_->find(intern(name));
  if (!r) return {};
  std::lock_guard lock(r->mutex);
  return {r->history.begin(), r->history.end()};
}

void Inspection::pause(const std::string& name) {
  if (name.empty()) {
    impl_->paused_all.store(true, std::memory_order_release);
    return;
  }
  InspectedAgent& r = impl_->record(intern(name));
  if (!r.paused.exchange(true, std::memory_order_acq_rel)) impl_->paused_agents.fetch_add(1);
}

void Inspection::resume(const std::string& name) {
  if (name.empty()) {
    impl_->paused_all.store(false, std::memory_order_release);
    for (InspectedAgent* r : impl_->all())
      if (r->paused.exchange(false, std::memory_order_acq_rel)) impl_->paused_agents.fetch_sub(1);
    impl_->wake_all();
    return;
  }
  InspectedAgent& r = impl_->record(intern(name));
  if (r.paused.exchange(false, std::memory_order_acq_rel)) impl_->paused_agents.fetch_sub(1);
  impl_->wake(name);
}

void Inspection::step(const std::string& name) {
  if (name.empty()) {
    for (InspectedAgent* r : impl_->all())
      if (impl_->paused(*r)) r->steps.fetch_add(1, std::memory_order_acq_rel);
    impl_->wake_all();
    return;
  }
  InspectedAgent& r = impl_->record(intern(name));
  if (!impl_->paused(r)) return;  // a running agent: nothing to step
  r.steps.fetch_add(1, std::memory_order_acq_rel);
  impl_->wake(name);
}

}  // namespace teamd
