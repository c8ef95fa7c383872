// MqttTransport: libmosquitto's threaded client (its network thread calls back here), one
// Outbox per host sent to and one Inbox per host received from, a thread that sends again
// what is not acknowledged. Presence: "up INC a,b" / "down INC" (the will) / "ended INC STATUS",
// retained on teamd/MAS/status/HOST. A host counted lost that comes back with the same
// incarnation is not taken back: it is told ("lost INC ITS_INC" on its ack topic) and joins
// again as a new incarnation, with a new will.
#include "mqtt_transport.h"

#include <mosquitto.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "directory_wire.h"
#include "reliable_streams.h"

namespace teamd::transport {
namespace {

std::once_flag mosquitto_initialised;
constexpr int kWillGraceMs = 300;     // a will believed after this (not when the broker went away)
constexpr int kReannounceMs = 8000;   // after a reconnection, a host silent this long is gone
constexpr int kTickMs = 50;           // the re-sender's tick: acknowledgements, re-sends, presence
constexpr int kAckEvery = 64;         // acknowledged at the latest after this many (else each tick)
constexpr int kRejoinHoldMs = 1000;   // told it was lost: its agents' news dropped this long first
constexpr int kRejoinFlushMs = 3000;  // ... and what it sent the others kept waits this at most
// Disconnected this long: the connection is made again here (libmosquitto's thread reconnects
// by itself within 1-2 s over TCP, but its loop ends on a TLS connection that breaks).
constexpr int kReconnectMs = 4000;

std::vector<std::string> split_on(const std::string& text, char by) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, by))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string join_with(const std::vector<std::string>& items, char by) {
  std::string out;
  for (const auto& i : items) {
    if (!out.empty()) out += by;
    out += i;
  }
  return out;
}

// Grows with each start: microseconds since the epoch, then the process id.
std::string new_incarnation() {
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return std::to_string(us) + std::to_string(1000000 + ::getpid() % 1000000);
}

class MqttTransport final : public Transport {
 public:
  explicit MqttTransport(MqttOptions options) : options_(std::move(options)) {
    std::call_once(mosquitto_initialised, [] { mosquitto_lib_init(); });
  }
  ~MqttTransport() override {
    stop(0, 0);
    if (mosq_) mosquitto_destroy(mosq_);
  }

  Expected<bool> start(const std::string& host, const std::vector<std::string>& agents,
                       TransportEvents& events) override {
    auto address = parse_broker_url(options_.broker);
    if (!address) return address.error();
    host_ = host;
    incarnation_ = new_incarnation();
    agents_ = agents;
    events_ = &events;
    const std::string client_id = "teamd-" + options_.mas + "-" + host_;
    mosq_ = mosquitto_new(client_id.c_str(), true, this);
    if (!mosq_) return Error{"cannot create an MQTT client"};
    mosquitto_int_option(mosq_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
    mosquitto_int_option(mosq_, MOSQ_OPT_TCP_NODELAY, 1);
    mosquitto_connect_callback_set(mosq_, [](mosquitto*, void* self, int rc) {
      static_cast<MqttTransport*>(self)->connected(rc);
    });
    mosquitto_disconnect_callback_set(mosq_, [](mosquitto*, void* self, int rc) {
      static_cast<MqttTransport*>(self)->disconnected(rc);
    });
    mosquitto_message_callback_set(mosq_, [](mosquitto*, void* self, const mosquitto_message* m) {
      static_cast<MqttTransport*>(self)->message(m);
    });
    mosquitto_publish_callback_set(mosq_, [](mosquitto*, void* self, int mid) {
      static_cast<MqttTransport*>(self)->published(mid);
    });
    const std::string will = "down " + incarnation_;
    if (mosquitto_will_set(mosq_, status_topic(options_.mas, host_).c_str(),
                           static_cast<int>(will.size()), will.data(), 1, true) != MOSQ_ERR_SUCCESS)
      return Error{"cannot set the MQTT will"};
    if (!options_.username.empty() &&
        mosquitto_username_pw_set(
            mosq_, options_.username.c_str(),
            options_.password.empty() ? nullptr : options_.password.c_str()) != MOSQ_ERR_SUCCESS)
      return Error{"cannot set the MQTT username"};
    if (address->tls || !options_.cafile.empty() || !options_.capath.empty()) {
      auto opt = [](const std::string& s) { return s.empty() ? nullptr : s.c_str(); };
      const int rc = mosquitto_tls_set(mosq_, opt(options_.cafile), opt(options_.capath),
                                       opt(options_.certfile), opt(options_.keyfile), nullptr);
      if (rc != MOSQ_ERR_SUCCESS) return Error{std::string("MQTT TLS: ") + mosquitto_strerror(rc)};
    }
    mosquitto_reconnect_delay_set(mosq_, 1, 2, false);
    // A broker not listening yet: tried again until the timeout (libmosquitto's thread
    // reconnects only once a first connection was made).
    const auto give_up =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.connect_timeout_ms);
    int rc = MOSQ_ERR_ERRNO;
    for (;;) {
      rc = mosquitto_connect_async(mosq_, address->host.c_str(), address->port,
                                   std::max(5, options_.keepalive_s));
      if (rc != MOSQ_ERR_ERRNO || std::chrono::steady_clock::now() >= give_up) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    if (rc != MOSQ_ERR_SUCCESS)
      return Error{
          "cannot connect to the MQTT broker " + options_.broker + ": " +
          (rc == MOSQ_ERR_ERRNO ? std::string(std::strerror(errno)) : mosquitto_strerror(rc))};
    if (mosquitto_loop_start(mosq_) != MOSQ_ERR_SUCCESS)
      return Error{"cannot start the MQTT client's thread"};
    loop_started_ = true;
    resender_ = std::thread([this] { resend_loop(); });
    std::unique_lock lock(mutex_);
    const bool answered =
        changed_.wait_for(lock, std::chrono::milliseconds(options_.connect_timeout_ms),
                          [&] { return ever_connected_ || refused_; });
    if (refused_)  // the broker's CONNACK said no: credentials, ACL or protocol
      return Error{"the MQTT broker " + options_.broker + " refused host " + host_ + " (" +
                   last_problem_ + ")"};
    if (!answered)
      return Error{"cannot connect to the MQTT broker " + options_.broker + " as host " + host_ +
                   " (" + last_problem_ + ")"};
    return true;
  }

  void announce(const std::vector<std::string>& agents) override {
    std::lock_guard lock(mutex_);
    agents_ = agents;
    if (connected_) publish_status_locked("up " + incarnation_ + " " + join_with(agents_, ','));
  }

  void publish_directory(const DirectoryEntries& entries) override {
    std::lock_guard lock(mutex_);
    directory_ = entries;
    if (connected_) publish_directory_locked();
  }

  Expected<bool> send(const Envelope& envelope) override {
    std::lock_guard lock(mutex_);
    if (closed_) return Error{"the transport is stopped"};
    auto it = outboxes_.find(envelope.to_host);
    if (it == outboxes_.end() || !peers_up_.count(envelope.to_host))
      return Error{"host " + envelope.to_host + " is not up"};
    // Counted lost there: what its agents say before they know it is dropped (a dead host's).
    if (rejoining_ && lost_by_.count(envelope.to_host)) return true;
    const std::string sender = envelope.sender.empty() ? "~" + host_ : envelope.sender;
    const std::string topic = inbox_topic(options_.mas, envelope.to_host, sender);
    const std::string payload = it->second.add(host_, incarnation_, topic, encode(envelope),
                                               std::chrono::steady_clock::now());
    if (connected_) publish_locked(topic, payload, 1, false);
    return true;
  }

  void stop(int status, int flush_ms) override {
    {
      std::unique_lock lock(mutex_);
      if (closed_ || !mosq_) return;
      changed_.wait_for(lock, std::chrono::milliseconds(flush_ms), [&] {
        for (const auto& [h, box] : outboxes_)
          if (peers_up_.count(h) && box.unacknowledged()) return false;
        return true;
      });
      if (connected_) {
        const int mid =
            publish_status_locked("ended " + incarnation_ + " " + std::to_string(status));
        changed_.wait_for(lock, std::chrono::milliseconds(flush_ms > 0 ? 1000 : 0),
                          [&] { return !connected_ || acknowledged_mids_.count(mid); });
      }
      closed_ = true;
    }
    changed_.notify_all();
    if (resender_.joinable()) resender_.join();
    mosquitto_disconnect(mosq_);
    if (loop_started_) mosquitto_loop_stop(mosq_, false);
    loop_started_ = false;
  }

 private:
  int publish_locked(const std::string& topic, const std::string& payload, int qos, bool retain) {
    int mid = 0;
    mosquitto_publish(mosq_, &mid, topic.c_str(), static_cast<int>(payload.size()), payload.data(),
                      qos, retain);
    return mid;
  }
  int publish_status_locked(const std::string& status) {
    return publish_locked(status_topic(options_.mas, host_), status, 1, true);
  }
  void publish_directory_locked() {
    publish_locked(directory_topic(options_.mas, host_),
                   encode_directory(DirectoryMessage{incarnation_, directory_}), 1, true);
  }
  // Another host's registrations, once its status and they are of one incarnation.
  void deliver_directory_locked(const std::string& host) {
    auto d = directories_.find(host);
    auto inc = incarnation_of_.find(host);
    if (d != directories_.end() && inc != incarnation_of_.end() &&
        d->second.incarnation == inc->second && peers_up_.count(host))
      events_->directory(host, d->second.entries);
  }
  void directory_message(const std::string& host, const std::string& payload) {
    if (host == host_) return;
    auto m = decode_directory(payload);
    if (!m) return;
    std::lock_guard lock(mutex_);
    if (closed_) return;
    directories_[host] = std::move(*m);
    deliver_directory_locked(host);
  }

  void connected(int rc) {
    if (rc != 0) {  // refused (credentials, ACL, protocol): no use waiting
      std::lock_guard lock(mutex_);
      last_problem_ = mosquitto_connack_string(rc);
      if (!ever_connected_) refused_ = true;
      changed_.notify_all();
      return;
    }
    const std::string prefix = "teamd/" + options_.mas + "/";
    mosquitto_subscribe(mosq_, nullptr, (prefix + "status/+").c_str(), 1);
    mosquitto_subscribe(mosq_, nullptr, (prefix + "df/+").c_str(), 1);
    mosquitto_subscribe(mosq_, nullptr, (prefix + "host/" + host_ + "/in/+").c_str(), 1);
    mosquitto_subscribe(mosq_, nullptr, (prefix + "host/" + host_ + "/ack/+").c_str(), 1);
    std::lock_guard lock(mutex_);
    if (closed_) return;
    connected_ = true;
    if (ever_connected_)  // a reconnection: every host up must announce itself again
      for (const std::string& h : peers_up_)
        unconfirmed_[h] =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(kReannounceMs);
    ever_connected_ = true;
    publish_status_locked("up " + incarnation_ + " " + join_with(agents_, ','));
    publish_directory_locked();
    resend_all_ = true;  // what the broker may not have: again, now
    if (reincarnating_) {
      reincarnating_ = rejoining_ = false;
      events_->joined_again();
    }
    changed_.notify_all();
  }

  void disconnected(int rc) {
    std::lock_guard lock(mutex_);
    if (connected_) disconnected_at_ = std::chrono::steady_clock::now();
    connected_ = false;
    pending_down_.clear();  // wills sent as the broker went away say nothing about their hosts
    if (rc != 0) last_problem_ = mosquitto_strerror(rc);
    changed_.notify_all();
  }

  void published(int mid) {
    std::lock_guard lock(mutex_);
    acknowledged_mids_.insert(mid);
    if (acknowledged_mids_.size() > 4096) acknowledged_mids_.erase(acknowledged_mids_.begin());
    changed_.notify_all();
  }

  void message(const mosquitto_message* m) {
    const std::string topic = m->topic;
    const std::string payload(static_cast<const char*>(m->payload),
                              static_cast<std::size_t>(m->payloadlen));
    const std::string prefix = "teamd/" + options_.mas + "/";
    if (topic.rfind(prefix, 0) != 0) return;
    const std::vector<std::string> parts = split_on(topic.substr(prefix.size()), '/');
    if (parts.size() == 2 && parts[0] == "status") return status(parts[1], payload);
    if (parts.size() == 2 && parts[0] == "df") return directory_message(parts[1], payload);
    if (parts.size() == 4 && parts[0] == "host" && parts[1] == host_ && parts[2] == "in")
      return inbox(parts[3], payload);
    if (parts.size() == 4 && parts[0] == "host" && parts[1] == host_ && parts[2] == "ack")
      return ack(parts[3], payload);
  }

  void status(const std::string& host, const std::string& payload) {
    if (host == host_ || payload.empty()) return;
    const std::vector<std::string> words = split_on(payload, ' ');
    if (words.size() < 2) return;
    HostPresence p;
    p.host = host;
    std::lock_guard lock(mutex_);
    if (closed_) return;
    auto& known = incarnation_of_[host];
    if (!known.empty() && older_incarnation(words[1], known)) return;  // a stale retained status
    known = words[1];
    unconfirmed_.erase(host);
    if (words[0] == "up") {
      if (auto lost = counted_lost_.find(host); lost != counted_lost_.end()) {
        if (lost->second == words[1]) {  // the same process back after this host counted it lost
          if (!told_lost_.count(host))
            std::fprintf(stderr,
                         "teamd: host %s is back after it was counted lost here: told so (it "
                         "joins again as a new incarnation)\n",
                         host.c_str());
          tell_lost_locked(host, std::chrono::steady_clock::now());
          return;
        }
        counted_lost_.erase(lost);
        told_lost_.erase(host);
      }
      p.up = true;
      if (words.size() > 2) p.agents = split_on(words[2], ',');
      outboxes_[host].peer(words[1]);  // a new process: what its old one missed is gone
      peers_up_.insert(host);
      pending_down_.erase(host);
      resend_all_ = true;
    } else if (words[0] == "down") {
      // A will: believed after a grace, unless this host's own connection drops meanwhile
      // (a broker that shuts down sends its clients' wills as it closes them).
      pending_down_[host] =
          std::chrono::steady_clock::now() + std::chrono::milliseconds(kWillGraceMs);
      return;
    } else {
      peers_up_.erase(host);
      pending_down_.erase(host);
      told_lost_.erase(host);
      if (words.size() > 2) p.ended_status = std::atoi(words[2].c_str());
    }
    events_->presence(p);
    if (p.up) deliver_directory_locked(host);
  }

  // Called with the lock held: `host` is gone (its will, or silent since a reconnection).
  // Counted lost for good under its incarnation: what it had not acknowledged is dropped,
  // what it sends from now on too; back with the same incarnation, it is told.
  void gone_locked(const std::string& host) {
    const bool was_up = peers_up_.erase(host) > 0;
    told_lost_.erase(host);
    auto inc = incarnation_of_.find(host);
    if (inc != incarnation_of_.end() && !inc->second.empty()) {
      auto lost = counted_lost_.find(host);
      const bool again = lost != counted_lost_.end() && lost->second == inc->second;
      counted_lost_[host] = inc->second;
      if (again && !was_up) return;  // its will again: counted lost already
    }
    outboxes_.erase(host);
    acks_due_.erase(host);
    events_->presence(HostPresence{host, false, {}, -1});
  }

  // `host` came back with the incarnation this host counted lost: "lost MY_INC ITS_INC" on
  // its ack topic (which the documented ACL lets each host write), again each retransmit
  // period while it is up so.
  void tell_lost_locked(const std::string& host, std::chrono::steady_clock::time_point now) {
    auto lost = counted_lost_.find(host);
    if (lost == counted_lost_.end()) return;
    publish_locked(ack_topic(options_.mas, host, host_),
                   "lost " + incarnation_ + " " + lost->second, 1, false);
    told_lost_[host] = now + std::chrono::milliseconds(options_.retransmit_ms);
  }

  // Told by `by` that it counted this host lost: the agents are told; what is queued for
  // `by` is dropped (it drops it); after a hold (the agents leave their teams meanwhile)
  // and once what the others have not acknowledged is through, a new incarnation.
  void lost_to_locked(const std::string& by, std::chrono::steady_clock::time_point now) {
    if (!lost_by_.insert(by).second) return;
    if (auto box = outboxes_.find(by); box != outboxes_.end()) {
      Outbox fresh;
      fresh.peer(box->second.peer_incarnation());
      box->second = std::move(fresh);
    }
    if (rejoining_) return;
    rejoining_ = true;
    rejoin_at_ = now + std::chrono::milliseconds(kRejoinHoldMs);
    rejoin_give_up_ = now + std::chrono::milliseconds(kRejoinFlushMs);
    events_->lost_to_others(by);
  }

  bool rejoin_due_locked(std::chrono::steady_clock::time_point now) const {
    if (!rejoining_ || reincarnating_ || now < rejoin_at_) return false;
    if (now >= rejoin_give_up_) return true;
    for (const auto& [h, box] : outboxes_)
      if (peers_up_.count(h) && !lost_by_.count(h) && box.unacknowledged()) return false;
    return true;
  }

  // On the re-sender's thread, without the lock: a new incarnation (fresh streams both
  // ways), and a new connection so that the broker holds the new will.
  void reincarnate() {
    std::string will;
    {
      std::lock_guard lock(mutex_);
      if (closed_) return;
      incarnation_ = new_incarnation();
      for (auto& [h, box] : outboxes_) {
        Outbox fresh;
        fresh.peer(box.peer_incarnation());
        box = std::move(fresh);
      }
      inboxes_.clear();
      acks_due_.clear();
      lost_by_.clear();
      reincarnating_ = true;
      will = "down " + incarnation_;
    }
    reconnect(&will);
  }

  // On the re-sender's thread, without the lock: libmosquitto's thread stopped (a clean
  // disconnection when connected: the broker forgets the will), the will replaced if
  // `will` is given, connected again by a new thread.
  void reconnect(const std::string* will) {
    mosquitto_disconnect(mosq_);
    mosquitto_loop_stop(mosq_, false);
    if (will)
      mosquitto_will_set(mosq_, status_topic(options_.mas, host_).c_str(),
                         static_cast<int>(will->size()), will->data(), 1, true);
    for (;;) {
      if (mosquitto_reconnect_async(mosq_) == MOSQ_ERR_SUCCESS) break;
      std::unique_lock lock(mutex_);
      if (changed_.wait_for(lock, std::chrono::milliseconds(500), [&] { return closed_; })) break;
    }
    mosquitto_loop_start(mosq_);
    std::lock_guard lock(mutex_);
    disconnected_at_ = std::chrono::steady_clock::now();  // the next try, if need be, later
  }

  // Wills past their grace, and hosts that did not announce themselves again after this
  // host reconnected (they went while the broker was away).
  void check_presence_locked(std::chrono::steady_clock::time_point now) {
    for (auto it = pending_down_.begin(); it != pending_down_.end();) {
      if (it->second > now) {
        ++it;
        continue;
      }
      const std::string host = it->first;
      it = pending_down_.erase(it);
      gone_locked(host);
    }
    for (auto it = unconfirmed_.begin(); it != unconfirmed_.end();) {
      if (it->second > now) {
        ++it;
        continue;
      }
      const std::string host = it->first;
      it = unconfirmed_.erase(it);
      if (peers_up_.count(host)) gone_locked(host);
    }
    for (auto& [host, due] : told_lost_)
      if (due <= now) tell_lost_locked(host, now);
  }

  void inbox(const std::string& sender, const std::string& payload) {
    auto s = decode_sequenced(payload);
    if (!s) return;
    std::vector<Envelope> deliver;
    {
      std::lock_guard lock(mutex_);
      if (closed_ || s->to_incarnation != incarnation_)
        return;  // for a process of this host that ended
      if (auto lost = counted_lost_.find(s->from_host);
          lost != counted_lost_.end() && lost->second == s->from_incarnation)
        return;  // from a process this host counted lost: not acknowledged either
      Inbox& in = inboxes_[s->from_host];
      for (std::string& body : in.accept(*s)) {
        auto e = decode(body);
        // The topic names the sender the broker let publish (its ACL); the envelope must agree.
        const std::string expected = e && e->sender.empty() ? "~" + s->from_host
                                     : e                    ? e->sender
                                                            : "";
        if (e && expected == sender && e->from_host == s->from_host && e->to_host == host_)
          deliver.push_back(std::move(*e));
      }
      // Acknowledged with the next tick of the re-sender (one acknowledgement for many), or
      // at once after many.
      auto& due = acks_due_[s->from_host];
      due = {s->from_incarnation, in.delivered(), due.unsent + 1};
      if (due.unsent >= kAckEvery) publish_ack_locked(s->from_host, due);
    }
    for (const Envelope& e : deliver) events_->received(e);  // this thread only: in order
  }

  struct AckDue {
    std::string incarnation;
    std::uint64_t delivered = 0;
    int unsent = 0;
  };
  void publish_ack_locked(const std::string& to, AckDue& due) {
    const std::string ack =
        incarnation_ + " " + due.incarnation + " " + std::to_string(due.delivered);
    publish_locked(ack_topic(options_.mas, to, host_), ack, 0, false);
    due.unsent = 0;
  }

  void ack(const std::string& from, const std::string& payload) {
    const std::vector<std::string> words = split_on(payload, ' ');
    if (words.size() == 3 && words[0] == "lost") {  // `from` counted this host lost
      std::lock_guard lock(mutex_);
      if (!closed_ && words[2] == incarnation_)
        lost_to_locked(from, std::chrono::steady_clock::now());
      return;
    }
    if (words.size() != 3 || words[1] != incarnation_) return;
    std::uint64_t n = 0;
    auto [ptr, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), n);
    if (ec != std::errc()) return;
    std::lock_guard lock(mutex_);
    auto it = outboxes_.find(from);
    if (it != outboxes_.end()) it->second.acknowledged(words[0], n);
    changed_.notify_all();
  }

  void resend_loop() {
    std::unique_lock lock(mutex_);
    while (!closed_) {
      changed_.wait_for(lock, std::chrono::milliseconds(kTickMs));
      if (closed_) continue;
      const auto now = std::chrono::steady_clock::now();
      if (!connected_) {
        if (ever_connected_ && now - disconnected_at_ > std::chrono::milliseconds(kReconnectMs)) {
          lock.unlock();
          reconnect(nullptr);
          lock.lock();
        }
        continue;
      }
      if (rejoin_due_locked(now)) {
        lock.unlock();
        reincarnate();
        lock.lock();
        continue;
      }
      check_presence_locked(now);
      for (auto& [h, due] : acks_due_)
        if (due.unsent > 0) publish_ack_locked(h, due);
      const auto older =
          resend_all_ ? now : now - std::chrono::milliseconds(options_.retransmit_ms);
      resend_all_ = false;
      for (auto& [h, box] : outboxes_) {
        if (!peers_up_.count(h)) continue;
        for (const Outbox::Pending* p : box.due(older, now))
          publish_locked(p->topic, p->payload, 1, false);
      }
    }
  }

  MqttOptions options_;
  std::string host_, incarnation_;
  std::vector<std::string> agents_;
  TransportEvents* events_ = nullptr;
  mosquitto* mosq_ = nullptr;
  bool loop_started_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool connected_ = false, ever_connected_ = false, closed_ = false, resend_all_ = false,
       refused_ = false;
  // Counted lost by others (lost_by_): rejoining_ until the new incarnation is up.
  bool rejoining_ = false, reincarnating_ = false;
  std::chrono::steady_clock::time_point rejoin_at_{}, rejoin_give_up_{}, disconnected_at_{};
  std::set<std::string> lost_by_;
  std::string last_problem_ = "no answer";
  std::map<std::string, Outbox> outboxes_;
  std::map<std::string, Inbox> inboxes_;
  std::map<std::string, AckDue> acks_due_;
  std::map<std::string, std::string> incarnation_of_;
  std::set<std::string> peers_up_;
  std::map<std::string, std::chrono::steady_clock::time_point> pending_down_, unconfirmed_;
  DirectoryEntries directory_;                           // this host's registrations
  std::map<std::string, DirectoryMessage> directories_;  // the others'
  std::map<std::string, std::string> counted_lost_;      // hosts counted lost -> that incarnation
  // Of those, the ones up again under it, told so: when to tell them again.
  std::map<std::string, std::chrono::steady_clock::time_point> told_lost_;
  std::set<int> acknowledged_mids_;
  std::thread resender_;
};

}  // namespace

std::unique_ptr<Transport> make_mqtt_transport(MqttOptions options) {
  return std::make_unique<MqttTransport>(std::move(options));
}

}  // namespace teamd::transport
