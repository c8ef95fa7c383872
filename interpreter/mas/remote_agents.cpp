// RemoteAgents (mas/remote_agents.h), and the runtime's side of it: attaching a transport,
// and teamd.create_agent_at(Host, Name, Source).
#include "mas/remote_agents.h"

#include <chrono>
#include <cstdio>

#include "agent/agent.h"
#include "mas/runtime.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term lost_percept(const std::string& agent) {
  return Term::structure(intern("member_lost"), {Term::atom(intern(agent))});
}

std::string remote_text_of(const Term& t) {
  return t.is_string() ? std::string(t.string_value()) : to_string(t);
}

}  // namespace

RemoteAgents::RemoteAgents(Runtime& runtime, Transport& transport, std::string host)
    : runtime_(runtime), transport_(transport), host_(std::move(host)) {}

RemoteAgents::~RemoteAgents() {
  *alive_ = false;
  stop(0);
}

Expected<bool> RemoteAgents::start() {
  return transport_.start(host_, runtime_.local_agent_names(), *this);
}

bool RemoteAgents::wait_for_hosts(const std::vector<std::string>& hosts, double timeout_s) {
  auto all_up = [&] {
    for (const std::string& h : hosts)
      if (h != host_ && !agents_of_.count(h)) return false;
    return true;
  };
  std::unique_lock lock(mutex_);
  if (timeout_s <= 0) {
    changed_.wait(lock, all_up);
    return true;
  }
  return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), all_up);
}

std::string RemoteAgents::host_of(AtomId agent) const {
  std::lock_guard lock(mutex_);
  auto it = host_of_.find(agent);
  return it == host_of_.end() ? "" : it->second;
}

Expected<bool> RemoteAgents::send(const Message& m) {
  const std::string to = host_of(m.receiver);
  if (to.empty()) return Error{"no agent " + std::string(atom_name(m.receiver))};
  Envelope e = addressed(Envelope::Kind::message, to, std::string(atom_name(m.sender)));
  e.receiver = std::string(atom_name(m.receiver));
  e.performative = std::string(atom_name(m.performative));
  e.content = to_string(m.content);
  e.message_id = m.id;
  e.in_reply_to = m.in_reply_to;
  return transport_.send(e);
}

std::vector<std::string> RemoteAgents::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [h, agents] : agents_of_)
    if (h != host_) out.insert(out.end(), agents.begin(), agents.end());
  return out;
}

std::vector<AtomId> RemoteAgents::atoms() const {
  std::vector<AtomId> out;
  for (const std::string& n : names()) out.push_back(intern(n));
  return out;
}

bool RemoteAgents::kill(const std::string& agent, const std::string& killer) {
  const std::string to = host_of(intern(agent));
  if (to.empty()) return false;
  Envelope e = addressed(Envelope::Kind::kill_agent, to, killer);
  e.receiver = agent;
  if (!transport_.send(e)) return false;
  std::lock_guard lock(mutex_);  // gone for this host at once, as a local kill is
  host_of_.erase(intern(agent));
  auto& list = agents_of_[to];
  std::erase(list, agent);
  return true;
}

// An envelope of `kind` from this host to `to_host`, sent on behalf of `sender`.
Envelope RemoteAgents::addressed(Envelope::Kind kind, const std::string& to_host,
                                 std::string sender) const {
  Envelope e;
  e.kind = kind;
  e.from_host = host_;
  e.to_host = to_host;
  e.sender = std::move(sender);
  return e;
}

Expected<bool> RemoteAgents::create_at(const std::string& host, const std::string& name,
                                       const std::string& source, const std::string& creator) {
  Envelope e = addressed(Envelope::Kind::create_agent, host, creator);
  e.receiver = name;
  e.content = source;
  return transport_.send(e);
}

void RemoteAgents::stop_others(int status, double deadline_ms, const std::string& by) {
  if (stop_received_) return;
  std::vector<std::string> hosts;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [h, agents] : agents_of_)
      if (h != host_) hosts.push_back(h);
  }
  for (const std::string& h : hosts) {
    Envelope e = addressed(Envelope::Kind::stop_mas, h, by);
    e.status = status;
    e.deadline_ms = deadline_ms;
    (void)transport_.send(e);
  }
}

void RemoteAgents::local_agents_changed() {
  if (!stopped_) transport_.announce(runtime_.local_agent_names());
}

void RemoteAgents::stop(int status) {
  if (stopped_.exchange(true)) return;
  transport_.stop(status);
}

void RemoteAgents::received(const Envelope& e) {
  switch (e.kind) {
    case Envelope::Kind::message: {
      if (!runtime_.find_agent(e.receiver)) return;  // killed meanwhile: as a local one, gone
      auto content = parse_term(e.content);
      if (!content.ok()) {
        std::fprintf(stderr, "teamd: a message from %s@%s to %s that is no term: %s\n",
                     e.sender.c_str(), e.from_host.c_str(), e.receiver.c_str(), e.content.c_str());
        return;
      }
      Message m;
      m.id = e.message_id;
      m.in_reply_to = e.in_reply_to;
      m.performative = intern(e.performative);
      m.sender = intern(e.sender);
      m.receiver = intern(e.receiver);
      m.content = std::move(*content.value);
      (void)runtime_.send(m);
      return;
    }
    case Envelope::Kind::kill_agent:
      (void)runtime_.kill_agent(e.receiver);
      return;
    case Envelope::Kind::create_agent:
      if (auto created = runtime_.create_agent(e.receiver, e.content); !created)
        std::fprintf(stderr, "teamd: %s asked from %s: %s\n", e.sender.c_str(), e.from_host.c_str(),
                     created.error().message.c_str());
      return;
    case Envelope::Kind::stop_mas:
      stop_received_ = true;
      runtime_.stop_mas_after(e.status, e.deadline_ms);
      return;
  }
}

void RemoteAgents::presence(const HostPresence& p) {
  if (p.host == host_) return;
  std::vector<std::string> gone, back;
  {
    std::lock_guard lock(mutex_);
    auto it = agents_of_.find(p.host);
    const std::vector<std::string> before =
        it == agents_of_.end() ? std::vector<std::string>{} : it->second;
    const std::vector<std::string> now = p.up ? p.agents : std::vector<std::string>{};
    for (const std::string& a : before)
      if (std::find(now.begin(), now.end(), a) == now.end()) {
        host_of_.erase(intern(a));
        // Killed on purpose (announced) is gone; a host that vanished loses its agents.
        if (!p.up && p.ended_status < 0 && lost_.insert(a).second) gone.push_back(a);
      }
    for (const std::string& a : now) {
      host_of_[intern(a)] = p.host;
      if (lost_.erase(a)) back.push_back(a);
    }
    if (p.up)
      agents_of_[p.host] = now;
    else
      agents_of_.erase(p.host);
  }
  changed_.notify_all();
  if (!p.up) {
    {
      std::lock_guard lock(mutex_);
      directory_of_.erase(p.host);
    }
    runtime_.remote_directory(p.host, {});  // its registrations went with it
  } else {
    DirectoryEntries entries;
    {
      std::lock_guard lock(mutex_);
      auto d = directory_of_.find(p.host);
      if (d != directory_of_.end()) entries = d->second;
    }
    if (!entries.empty()) runtime_.remote_directory(p.host, std::move(entries));
  }
  if (!gone.empty() || !back.empty()) {
    for (const std::string& local : runtime_.local_agent_names()) {
      for (const std::string& a : gone) runtime_.add_percept(local, lost_percept(a));
      for (const std::string& a : back) runtime_.remove_percept(local, lost_percept(a));
    }
  }
  if (!p.up)
    std::fprintf(stderr, "teamd: host %s is gone (%s)\n", p.host.c_str(),
                 p.ended_status >= 0
                     ? ("ended with status " + std::to_string(p.ended_status)).c_str()
                     : "died or cut off");
}

// The others counted this host lost and repaired without it: each local agent is told it
// was lost itself (member_lost(Me): the teamwork library leaves its teams).
void RemoteAgents::lost_to_others(const std::string& by_host) {
  std::vector<std::string> told;
  {
    std::lock_guard lock(mutex_);
    if (counted_lost_) return;
    counted_lost_ = true;
    self_lost_ = runtime_.local_agent_names();
    told = self_lost_;
  }
  std::fprintf(stderr,
               "teamd: host %s was counted lost by %s while cut off: its agents leave their "
               "teams; it joins again as a new incarnation\n",
               host_.c_str(), by_host.empty() ? "the others" : by_host.c_str());
  for (const std::string& a : told) runtime_.add_percept(a, lost_percept(a));
}

void RemoteAgents::joined_again() {
  std::vector<std::string> told;
  {
    std::lock_guard lock(mutex_);
    if (!counted_lost_) return;
    counted_lost_ = false;
    told.swap(self_lost_);
  }
  for (const std::string& a : told) runtime_.remove_percept(a, lost_percept(a));
  std::fprintf(stderr, "teamd: host %s joined again\n", host_.c_str());
}

void RemoteAgents::directory(const std::string& host, const DirectoryEntries& entries) {
  if (host == host_) return;
  bool up = false;
  {
    std::lock_guard lock(mutex_);
    directory_of_[host] = entries;
    up = agents_of_.count(host) > 0;
  }
  if (up) runtime_.remote_directory(host, entries);
}

void RemoteAgents::local_directory_changed(const DirectoryEntries& entries) {
  if (!stopped_) transport_.publish_directory(entries);
}

// ---- the runtime's side ----

void Runtime::remote_directory(const std::string& host, DirectoryFacilitator::Entries entries) {
  for (const auto& [subscriber, provider, service] :
       directory_.set_remote(host, std::move(entries)))
    tell_provider(subscriber, provider, service);
}

Expected<bool> Runtime::attach_transport(Transport& transport, const std::string& host) {
  if (remote_) return Error{"a transport is attached already"};
  remote_ = std::make_unique<RemoteAgents>(*this, transport, host);
  options_.exit_when_idle = false;  // this host's agents wait for the others' messages
  actions_.add(
      "teamd.create_agent_at", CppAction([this](ActionCall& call) {
        if (auto wrong = ActionResult::check_arity(call, "teamd.create_agent_at", 3, 3))
          return *wrong;
        const std::string host = remote_text_of(call.arg(0)), name = remote_text_of(call.arg(1)),
                          source = remote_text_of(call.arg(2));
        if (host == remote_->host()) {
          auto created = create_agent(name, source);
          return created ? ActionResult::success() : ActionResult::error(created.error().message);
        }
        auto sent = remote_->create_at(host, name, source, call.agent_name());
        return sent ? ActionResult::success() : ActionResult::error(sent.error().message);
      }));
  directory_.on_local_change([this, remote = remote_.get(), alive = remote_->alive()] {
    if (*alive) remote->local_directory_changed(directory_.local());
  });
  return remote_->start();
}

std::vector<std::string> Runtime::local_agent_names() const {
  std::shared_lock lock(agents_mutex_);
  std::vector<std::string> names;
  for (const auto& agent : agents_)
    if (!agent->stopped() && by_name_.count(agent->name_atom())) names.push_back(agent->name());
  return names;
}

}  // namespace teamd
