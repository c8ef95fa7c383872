// LocalBus (<teamd/transport.h>): transports between runtimes of one process. Each host's
// envelopes go through one queue and one delivery thread per receiving host, so that a
// sender never runs the receiver's code (as over a network) and order per sender is kept.
#include <teamd/transport.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace teamd {

struct LocalBus::State {
  struct Member {
    TransportEvents* events = nullptr;
    std::vector<std::string> agents;
    DirectoryEntries directory;
    bool up = false;
    bool cut = false;  // LocalBus::cut: gone for the others, its sends dropped
    std::deque<std::function<void()>> queue;  // what to call on this member, in order
    std::condition_variable wake;
    std::thread worker;
    bool closing = false;
  };
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<Member>> members;

  // Called with `mutex` held: `call` runs on `to`'s delivery thread.
  void post(Member& to, std::function<void()> call) {
    to.queue.push_back(std::move(call));
    to.wake.notify_one();
  }
  void tell_others(const std::string& host, const HostPresence& p) {
    for (auto& [name, m] : members)
      if (name != host && m->up) post(*m, [events = m->events, p] { events->presence(p); });
  }
  void run_worker(Member& m) {
    std::unique_lock lock(mutex);
    for (;;) {
      m.wake.wait(lock, [&] { return m.closing || !m.queue.empty(); });
      if (m.queue.empty()) return;  // closing, all delivered
      auto call = std::move(m.queue.front());
      m.queue.pop_front();
      lock.unlock();
      call();
      lock.lock();
    }
  }
};

namespace {

class LocalTransport final : public Transport {
 public:
  explicit LocalTransport(std::shared_ptr<LocalBus::State> state) : state_(std::move(state)) {}
  ~LocalTransport() override { stop(0, 0); }

  Expected<bool> start(const std::string& host, const std::vector<std::string>& agents,
                       TransportEvents& events) override {
    std::lock_guard lock(state_->mutex);
    auto& slot = state_->members[host];
    if (slot && slot->up) return Error{"host " + host + " is already on the bus"};
    slot = std::make_unique<LocalBus::State::Member>();
    host_ = host;
    member_ = slot.get();
    member_->events = &events;
    member_->agents = agents;
    member_->up = true;
    member_->worker = std::thread([state = state_.get(), m = member_] { state->run_worker(*m); });
    state_->tell_others(host_, HostPresence{host_, true, agents, -1});
    for (auto& [name, m] : state_->members)  // the others, as retained statuses arrive
      if (name != host_ && m->up)
        state_->post(*member_,
                     [&events, p = HostPresence{name, true, m->agents, -1}, d = m->directory] {
                       events.presence(p);
                       events.directory(p.host, d);
                     });
    return true;
  }

  void announce(const std::vector<std::string>& agents) override {
    std::lock_guard lock(state_->mutex);
    if (!member_ || !member_->up) return;
    member_->agents = agents;
    state_->tell_others(host_, HostPresence{host_, true, agents, -1});
  }

  void publish_directory(const DirectoryEntries& entries) override {
    std::lock_guard lock(state_->mutex);
    if (!member_) return;
    member_->directory = entries;
    if (!member_->up) return;
    for (auto& [name, m] : state_->members)
      if (name != host_ && m->up)
        state_->post(
            *m, [events = m->events, host = host_, entries] { events->directory(host, entries); });
  }

  Expected<bool> send(const Envelope& envelope) override {
    std::lock_guard lock(state_->mutex);
    if (member_ && member_->cut) return true;  // cut off: lost on the way
    if (!member_ || !member_->up) return Error{"host " + host_ + " is not on the bus"};
    auto it = state_->members.find(envelope.to_host);
    if (it == state_->members.end() || !it->second->up)
      return Error{"host " + envelope.to_host + " is not up"};
    // Through the wire form, as a network would carry it.
    state_->post(*it->second, [events = it->second->events, bytes = encode(envelope)] {
      if (auto e = decode(bytes)) events->received(*e);
    });
    return true;
  }

  void stop(int status, int) override {
    std::thread worker;
    {
      std::lock_guard lock(state_->mutex);
      if (!member_) return;
      if (member_->up) {
        member_->up = false;
        state_->tell_others(host_, HostPresence{host_, false, {}, status});
      }
      member_->closing = true;
      member_->wake.notify_one();
      worker = std::move(member_->worker);
      member_ = nullptr;
    }
    if (worker.joinable()) worker.join();
  }

 private:
  std::shared_ptr<LocalBus::State> state_;
  std::string host_;
  LocalBus::State::Member* member_ = nullptr;
};

}  // namespace

LocalBus::LocalBus() : state_(std::make_shared<State>()) {}
LocalBus::~LocalBus() = default;

std::unique_ptr<Transport> LocalBus::transport() {
  return std::make_unique<LocalTransport>(state_);
}

void LocalBus::cut(const std::string& host) {
  std::lock_guard lock(state_->mutex);
  auto it = state_->members.find(host);
  if (it == state_->members.end() || !it->second->up) return;
  it->second->up = false;
  it->second->cut = true;
  state_->tell_others(host, HostPresence{host, false, {}, -1});
}

void LocalBus::rejoin(const std::string& host) {
  std::lock_guard lock(state_->mutex);
  auto it = state_->members.find(host);
  if (it == state_->members.end() || !it->second->cut) return;
  State::Member& m = *it->second;
  for (auto& [name, other] : state_->members)  // every other host counted it lost
    if (name != host && other->up)
      state_->post(m, [events = m.events, by = name] { events->lost_to_others(by); });
  m.cut = false;
  m.up = true;
  state_->tell_others(host, HostPresence{host, true, m.agents, -1});
  for (auto& [name, other] : state_->members)
    if (name != host && other->up)
      state_->post(*other,
                   [events = other->events, host, d = m.directory] { events->directory(host, d); });
  state_->post(m, [events = m.events] { events->joined_again(); });
}

}  // namespace teamd
