// The connection manager: connect -> (teamd: HELLO) -> ready -> on error reset and reconnect
// with backoff. Everything below runs on the session's strand; `gen_` (the link generation)
// makes handlers of an old link harmless.
#include "session/robot_session.h"

#include <spdlog/spdlog.h>

#include <array>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>

#include "link/link_factory.h"
#include "protocol/legacy_profile.h"
#include "protocol/teamd_profile.h"
#include "session/outbound_queue.h"
#include "wire/message_codec.h"

namespace teamd::nxt {

namespace asio = boost::asio;

const char* link_state_name(LinkState s) {
  switch (s) {
    case LinkState::connected:
      return "connected";
    case LinkState::disconnected:
      return "disconnected";
    case LinkState::connect_failed:
      return "connect_failed";
    case LinkState::gave_up:
      return "gave_up";
  }
  return "unknown";
}

class RobotSession::Impl : public std::enable_shared_from_this<Impl> {
 public:
  Impl(asio::io_context& io, const Clock& clock, SessionOptions options)
      : strand_(asio::make_strand(io)),
        clock_(clock),
        o_(std::move(options)),
        queue_(o_.profile == ProfileKind::legacy ? std::numeric_limits<std::size_t>::max()
                                                 : o_.max_in_flight_bytes),
        retry_timer_(strand_),
        heartbeat_timer_(strand_),
        rng_(o_.seed ? o_.seed : std::random_device{}()) {
    queue_.keep_sent_across_links(o_.profile == ProfileKind::legacy);
    char token[17];
    std::snprintf(token, sizeof token, "%08x",
                  static_cast<unsigned>(std::random_device{}() ^ rng_()));
    token_ = token;
  }

  // --- public API, posted onto the strand -------------------------------------------------
  void start() {
    asio::post(strand_, [self = shared_from_this()] {
      if (self->phase_ != Phase::idle) return;
      if (self->o_.profile == ProfileKind::legacy) {
        spdlog::info(
            "nxt {}: legacy profile: the robot has no command ids (a 'done' completes the "
            "oldest outstanding goto; attend and start_search complete at once), no "
            "heartbeat (a dead link shows only as a socket error), no pose reports",
            self->o_.name);
      }
      self->connect();
    });
  }

  CommandId command(Command command, OutcomeHandler done) {
    const CommandId id = next_id_.fetch_add(1);
    asio::post(strand_, [self = shared_from_this(), id, command = std::move(command),
                         done = std::move(done)]() mutable {
      if (self->phase_ == Phase::stopping || self->phase_ == Phase::stopped) {
        if (done) done(CommandOutcome{id, command, false, self->stopped_reason_});
        return;
      }
      self->queue_.add(id, std::move(command), std::move(done));
      self->update_stats();
      self->pump();
    });
    return id;
  }

  void stop(std::function<void()> done) {
    asio::post(strand_, [self = shared_from_this(), done = std::move(done)]() mutable {
      if (self->phase_ == Phase::stopped || self->phase_ == Phase::stopping) {
        if (done) done();
        return;
      }
      const bool was_ready = self->phase_ == Phase::ready;
      self->phase_ = Phase::stopping;
      self->stopped_reason_ = "session stopped";
      self->retry_timer_.cancel();
      self->heartbeat_timer_.cancel();
      self->run(self->queue_.fail_all("session stopped"));
      if (was_ready) self->emit_link(LinkState::disconnected, "session stopped");
      ++self->gen_;
      if (!self->link_) {
        self->phase_ = Phase::stopped;
        if (done) done();
        return;
      }
      // Motors off before the link closes (every way teamd stops comes here): a robot left
      // alone drives on with its last command. The 2012 programs have no such message.
      if (was_ready && self->o_.profile == ProfileKind::teamd) {
        self->send_text(format_pc_message(PcHalt{}));  // gen_ moved on: its outcome is ignored
      }
      std::shared_ptr<RobotLink> link = std::move(self->link_);
      link->async_close(self->o_.close_linger_ms, [self, link, done = std::move(done)] {
        self->phase_ = Phase::stopped;
        self->update_stats();
        if (done) done();
      });
    });
  }

  // The owner is going away: no more callbacks, close the link now.
  void shutdown() {
    asio::post(strand_, [self = shared_from_this()] {
      self->on_event_ = nullptr;
      self->on_link_ = nullptr;
      self->queue_.fail_all("session destroyed");  // handlers dropped, not run: owner is gone
      self->phase_ = Phase::stopped;
      self->retry_timer_.cancel();
      self->heartbeat_timer_.cancel();
      self->drop_link(false);
    });
  }

  SessionStats stats() const {
    std::lock_guard lock(stats_mutex_);
    return stats_;
  }

  const std::string& name() const { return o_.name; }
  EventHandler on_event_;
  LinkHandler on_link_;

 private:
  enum class Phase { idle, connecting, handshaking, ready, waiting, stopping, stopped };

  // --- connecting --------------------------------------------------------------------------
  void connect() {
    phase_ = Phase::connecting;
    ++gen_;
    decoder_ = MessageDecoder(robot_max_payload);  // a LeJOS robot never sends more per packet
    auto link = o_.link_factory ? o_.link_factory() : make_link(strand_, clock_, o_.url, o_.name);
    if (!link) return attempt_failed(link.error().message);
    link_ = std::move(*link);
    link_->async_connect(o_.connect_timeout_ms, [self = shared_from_this(), gen = gen_](Status st) {
      if (gen != self->gen_) return;
      if (!st) return self->attempt_failed(st.error().message);
      self->on_connected();
    });
  }

  void on_connected() {
    last_rx_ms_ = clock_.now_ms();
    queue_.new_link();
    read_loop();
    if (o_.profile == ProfileKind::teamd) {
      phase_ = Phase::handshaking;
      send_text(format_pc_message(PcHello{token_, teamd_protocol_version}));
      heartbeat();
    } else {
      become_ready();
    }
  }

  void become_ready() {
    phase_ = Phase::ready;
    failures_ = 0;
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.connects;
      stats_.connected = true;
    }
    spdlog::info("nxt {}: connected ({}, {} profile)", o_.name, o_.url, profile_name(o_.profile));
    emit_link(LinkState::connected, "");
    pump();
  }

  void attempt_failed(const std::string& reason) {
    ++failures_;
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.failed_attempts;
    }
    spdlog::warn("nxt {}: connection attempt {} failed: {}", o_.name, failures_, reason);
    drop_link(false);
    emit_link(LinkState::connect_failed, reason);
    if (o_.max_connect_attempts && failures_ >= o_.max_connect_attempts) return give_up(reason);
    schedule_retry();
  }

  // Any failure of the current link; what it means depends on how far we got.
  void link_lost(const std::string& reason, bool polite = false) {
    if (phase_ == Phase::ready) {
      {
        std::lock_guard lock(stats_mutex_);
        ++stats_.disconnects;
        stats_.connected = false;
      }
      spdlog::warn("nxt {}: link lost: {}", o_.name, reason);
      drop_link(polite);
      emit_link(LinkState::disconnected, reason);
      schedule_retry();
    } else if (phase_ == Phase::connecting || phase_ == Phase::handshaking) {
      attempt_failed(reason);
    }
  }

  void schedule_retry() {
    phase_ = Phase::waiting;
    // LeJOS wants no instant reconnect: even after a clean drop wait the initial backoff.
    const double exp = std::pow(
        2.0, static_cast<double>(std::min<std::size_t>(failures_ ? failures_ - 1 : 0, 20)));
    double delay = std::min(o_.backoff_max_ms, o_.backoff_initial_ms * exp);
    delay *= 1.0 + o_.backoff_jitter * std::uniform_real_distribution<double>(-1, 1)(rng_);
    retry_timer_.expires_after(clock_.real_duration(delay));
    retry_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (ec || self->phase_ != Phase::waiting) return;
      self->connect();
    });
  }

  void give_up(const std::string& reason) {
    phase_ = Phase::stopped;
    stopped_reason_ = "robot " + o_.name + " unreachable: " + reason;
    spdlog::error("nxt {}: giving up after {} attempts: {}", o_.name, failures_, reason);
    emit_link(LinkState::gave_up, reason);
    run(queue_.fail_all(stopped_reason_));
  }

  void drop_link(bool polite) {
    ++gen_;
    heartbeat_timer_.cancel();
    if (!link_) return;
    // Not destroyed here: we may be inside one of its handlers.
    std::shared_ptr<RobotLink> link = std::move(link_);
    if (polite) {
      link->async_close(o_.close_linger_ms, [link] {});
    } else {
      link->abort();
      asio::post(strand_, [link] {});
    }
  }

  // --- reading -----------------------------------------------------------------------------
  void read_loop() {
    link_->async_read_some(buffer_, [self = shared_from_this(), gen = gen_](Result<std::size_t> r) {
      if (gen != self->gen_) return;
      if (!r) {
        if (self->decoder_.has_pending()) {
          self->bad_input(make_error(ErrorKind::truncated, "link ended inside a message",
                                     self->decoder_.pending()));
          return;
        }
        return self->link_lost(r.error().message);
      }
      std::vector<std::string> messages;
      auto st = self->decoder_.feed(std::span(self->buffer_.data(), *r), messages);
      for (const auto& m : messages) {
        self->handle_text(m);
        if (gen != self->gen_) return;  // the message reset the link
      }
      if (!st) return self->bad_input(st.error());
      if (self->decoder_.end_of_stream())
        return self->link_lost("the robot ended the stream (00 00)");
      self->read_loop();
    });
  }

  void bad_input(const Error& e) {
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.bad_inputs;
    }
    spdlog::warn("nxt {}: bad input from the robot ({}): {}: {} [bytes: {}]; resetting the link",
                 o_.name, o_.url, error_kind_name(e.kind), e.message, hex_bytes(e.bytes));
    link_lost(std::string("bad input: ") + error_kind_name(e.kind), true);
  }

  void handle_text(const std::string& text) {
    last_rx_ms_ = clock_.now_ms();
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.frames_received;
    }
    auto parsed = o_.profile == ProfileKind::teamd ? parse_robot_message(text)
                                                   : parse_legacy_robot_message(text);
    if (!parsed) return bad_input(parsed.error());
    std::visit([this](const auto& m) { handle(m); }, *parsed);
  }

  void handle(const Hello& h) {
    if (h.version != teamd_protocol_version) {
      spdlog::warn("nxt {}: robot speaks protocol version {}, bridge {}", o_.name, h.version,
                   teamd_protocol_version);
    }
    if (boot_ && *boot_ != h.boot) {
      spdlog::warn("nxt {}: robot program restarted (boot {} -> {})", o_.name, *boot_, h.boot);
      run(queue_.fail_acknowledged("robot restarted"));
    }
    boot_ = h.boot;
    emit_event(h);
    if (phase_ == Phase::handshaking) become_ready();
  }
  void handle(const Ack& a) {
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.commands_acked;
    }
    queue_.on_ack(a.id);
    pump();
  }
  void handle(const Done& d) { finish(d.id, true, ""); }
  void handle(const Fail& f) { finish(f.id, false, f.reason); }
  void handle(const Ping& p) { send_text(format_pc_message(Pong{p.n})); }
  void handle(const Pong& p) {  // the heartbeat's round trip (the inspector's robots view)
    if (p.n != ping_n_) return;
    std::lock_guard lock(stats_mutex_);
    stats_.heartbeat_rtt_ms = clock_.now_ms() - ping_sent_ms_;
  }
  void handle(const RobotError& e) {
    spdlog::warn("nxt {}: the robot reports an error: {}", o_.name, e.text);
    emit_event(e);
  }
  void handle(const LegacyDone&) {
    if (auto id = queue_.oldest_sent(CommandKind::go_to)) return finish(*id, true, "");
    spdlog::warn("nxt {}: 'done' with no goto outstanding (ignored)", o_.name);
  }
  template <class Event>
  void handle(const Event& e) {
    emit_event(e);
  }

  void finish(CommandId id, bool ok, const std::string& reason) {
    if (auto c = queue_.complete(id, ok, reason)) {
      std::vector<OutboundQueue::Completed> one;
      one.push_back(std::move(*c));
      run(std::move(one));
    }
    // An unknown id is a duplicate DONE after a resend: the command already completed.
    pump();
  }

  // --- writing -----------------------------------------------------------------------------
  void pump() {
    if (phase_ != Phase::ready) return;
    auto sends = queue_.take_sendable([](CommandId id, const Command& c) {
      return 4 + format_pc_message(PcCommand{id, c}).size();  // packet header + writeUTF length
    });
    for (auto& s : sends) {
      {
        std::lock_guard lock(stats_mutex_);
        ++stats_.commands_sent;
      }
      if (o_.profile == ProfileKind::teamd) {
        send_text(format_pc_message(PcCommand{s.id, s.command}));
      } else {
        send_legacy(s.id, s.command);
      }
      if (phase_ != Phase::ready) return;
    }
    update_stats();
  }

  void send_legacy(CommandId id, const Command& c) {
    switch (c.kind) {
      case CommandKind::go_to: {
        const int key = c.key > 0 ? c.key : ++legacy_key_;
        send_text(format_legacy_target({key, c.x, c.y, c.colour.empty() ? "Red" : c.colour}));
        return;
      }
      case CommandKind::attend:
      case CommandKind::start_search:
        // The 2012 doctor attends on arrival by itself; the rescuer tours once switched on.
        return finish(id, true, "");
      default:
        return finish(id, false,
                      std::string("not supported by legacy robots: ") +
                          std::string(command_kind_name(c.kind)));
    }
  }

  void send_text(const std::string& text) {
    std::vector<std::uint8_t> bytes;
    if (auto st = encode_message(text, pc_max_payload, bytes); !st) {
      spdlog::error("nxt {}: cannot encode '{}': {}", o_.name, text, st.error().describe());
      return;
    }
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.frames_sent;
    }
    link_->async_write(std::move(bytes), [self = shared_from_this(), gen = gen_](Status st) {
      if (gen != self->gen_ || st) return;
      self->link_lost(st.error().message);
    });
  }

  void heartbeat() {
    heartbeat_timer_.expires_after(clock_.real_duration(o_.heartbeat_interval_ms));
    heartbeat_timer_.async_wait(
        [self = shared_from_this(), gen = gen_](const boost::system::error_code& ec) {
          if (ec || gen != self->gen_) return;
          const double silent = self->clock_.now_ms() - self->last_rx_ms_;
          if (silent > self->o_.heartbeat_timeout_ms) {
            if (self->phase_ == Phase::handshaking) {
              return self->link_lost("no HELLO from the robot within " +
                                         std::to_string(static_cast<long>(silent)) +
                                         " ms (a 2012 robot? use the legacy profile)",
                                     true);
            }
            return self->link_lost("heartbeat timeout: nothing from the robot for " +
                                       std::to_string(static_cast<long>(silent)) + " ms",
                                   true);
          }
          self->ping_sent_ms_ = self->clock_.now_ms();
          self->send_text(format_pc_message(Ping{++self->ping_n_}));
          if (gen == self->gen_) self->heartbeat();
        });
  }

  // --- callbacks ---------------------------------------------------------------------------
  void run(std::vector<OutboundQueue::Completed> done) {
    update_stats();
    for (auto& c : done) {
      if (c.handler) c.handler(c.outcome);
    }
  }
  template <class Event>
  void emit_event(const Event& e) {
    if (on_event_) on_event_(o_.name, RobotEvent{e});
  }
  void emit_link(LinkState s, const std::string& reason) {
    if (on_link_) on_link_(LinkEvent{s, o_.name, reason});
  }
  void update_stats() {
    std::lock_guard lock(stats_mutex_);
    stats_.outstanding = queue_.size();
    stats_.resends = queue_.resends();
  }

  asio::strand<asio::io_context::executor_type> strand_;
  const Clock clock_;  // a copy (same timeline): async handlers may outlive the owner's clock
  SessionOptions o_;
  OutboundQueue queue_;
  asio::steady_timer retry_timer_, heartbeat_timer_;
  std::mt19937_64 rng_;
  std::string token_;
  Phase phase_ = Phase::idle;
  std::string stopped_reason_ = "session stopped";
  std::unique_ptr<RobotLink> link_;
  std::uint64_t gen_ = 0;
  MessageDecoder decoder_;
  std::array<std::uint8_t, 512> buffer_{};
  double last_rx_ms_ = 0;
  std::uint32_t ping_n_ = 0;
  double ping_sent_ms_ = 0;
  std::optional<std::uint32_t> boot_;
  std::size_t failures_ = 0;  // consecutive failed attempts
  int legacy_key_ = 0;
  std::atomic<CommandId> next_id_{1};
  mutable std::mutex stats_mutex_;
  SessionStats stats_;
};

RobotSession::RobotSession(asio::io_context& io, const Clock& clock, SessionOptions options)
    : impl_(std::make_shared<Impl>(io, clock, std::move(options))) {}
RobotSession::~RobotSession() { impl_->shutdown(); }
void RobotSession::on_event(EventHandler handler) { impl_->on_event_ = std::move(handler); }
void RobotSession::on_link(LinkHandler handler) { impl_->on_link_ = std::move(handler); }
void RobotSession::start() { impl_->start(); }
CommandId RobotSession::command(Command command, OutcomeHandler done) {
  return impl_->command(std::move(command), std::move(done));
}
void RobotSession::stop(std::function<void()> done) { impl_->stop(std::move(done)); }
const std::string& RobotSession::name() const { return impl_->name(); }
SessionStats RobotSession::stats() const { return impl_->stats(); }

}  // namespace teamd::nxt
