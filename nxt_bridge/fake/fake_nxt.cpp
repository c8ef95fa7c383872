// The fake NXT's link server and clock: accept one connection at a time, feed the robot
// program, step the world on a timer, send what the program says (with injected faults).
// Handlers run on the strand and take `mutex_`, which also guards the public accessors.
#include "fake/fake_nxt.h"

#include <spdlog/spdlog.h>

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <deque>
#include <mutex>
#include <random>

#include "fake/robot_brain.h"
#include "fake/svg.h"
#include "link/faulty_link.h"
#include "link/link_factory.h"
#include "wire/message_codec.h"

namespace teamd::nxt {

namespace asio = boost::asio;
using Bytes = std::vector<std::uint8_t>;

class FakeNxt::Impl : public std::enable_shared_from_this<Impl> {
 public:
  Impl(asio::io_context& io, const Clock& clock, FakeOptions o)
      : strand_(asio::make_strand(io)),
        clock_(clock),
        o_(std::move(o)),
        brain_(BrainOptions{o_.role, o_.profile, o_.name, o_.seed, o_.boot, o_.speed_cm_s},
               o_.arena, o_.start.value_or(start_pose_for(o_.name, o_.role))),
        tick_(strand_),
        sim_next_(clock.now_ms()),
        fault_rng_(o_.seed * 104729 + 17) {
    next_random_drop_ms_ = clock.now_ms() + random_drop_gap_ms();
  }

  Result<std::string> listen(const std::string& url) {
    std::lock_guard lock(mutex_);
    auto listener = make_listener(strand_, clock_, url);
    if (!listener) return listener.error();
    listener_ = std::move(*listener);
    const std::string actual = listener_->url();
    asio::post(strand_, [self = shared_from_this()] {
      std::lock_guard lock(self->mutex_);
      self->accept_next();
      self->tick();
    });
    return actual;
  }

  void stop() {
    asio::post(strand_, [self = shared_from_this()] {
      std::lock_guard lock(self->mutex_);
      if (self->stopped_) return;
      self->stopped_ = true;
      self->tick_.cancel();
      if (self->listener_) self->listener_->close();
      if (self->link_) {
        ++self->gen_;
        std::shared_ptr<RobotLink> link = std::move(self->link_);
        link->async_close(100, [link] {});
      }
    });
  }

  bool remove_sheet(int key) {
    std::lock_guard lock(mutex_);
    return brain_.remove_sheet(key);
  }

  FakeSnapshot snapshot() const {
    std::lock_guard lock(mutex_);
    FakeSnapshot s;
    s.truth = brain_.world().truth();
    s.odometry = brain_.world().odometry();
    s.sim_ms = brain_.sim_ms();
    s.connections = connections_;
    s.messages_sent = sent_msgs_;
    s.messages_received = received_msgs_;
    s.links_dropped_by_faults = fault_drops_;
    s.frames_corrupted = frames_corrupted_;
    s.reports_repeated = brain_.reports_repeated();
    s.halts = brain_.halts();
    s.removed_keys = brain_.removed_keys();
    s.beeps = brain_.beeps();
    s.legacy_done_sent = brain_.legacy_done_sent();
    s.connected = link_ != nullptr;
    s.searching = brain_.searching();
    s.executions = brain_.all_executions();
    s.reported_keys = brain_.reported_keys();
    return s;
  }

  std::string svg() const {
    std::lock_guard lock(mutex_);
    return render_svg(brain_.world(), o_.name + " (" + std::string(role_name(o_.role)) + ", " +
                                          std::string(profile_name(o_.profile)) + ")");
  }

  World world() const {
    std::lock_guard lock(mutex_);
    return brain_.world();
  }

  const std::string& name() const { return o_.name; }

 private:
  // --- connections (mutex_ held) -----------------------------------------------------------
  void accept_next() {
    if (stopped_ || !listener_) return;
    // Weak: the listener (owned by us) keeps this handler, which must not keep us alive.
    listener_->async_accept([weak = weak_from_this()](Result<std::unique_ptr<RobotLink>> r) {
      auto self = weak.lock();
      if (!self) return;
      std::lock_guard lock(self->mutex_);
      if (self->stopped_) return;
      if (!r) {
        if (r.error().kind == ErrorKind::closed) return;
        spdlog::warn("fake-nxt {}: accept failed: {}", self->o_.name, r.error().describe());
        return self->accept_next();
      }
      self->on_accept(std::move(*r));
    });
  }

  void on_accept(std::unique_ptr<RobotLink> link) {
    const FaultPlan& f = o_.faults;
    if (clock_.now_ms() < f.refuse_s * 1000) {
      spdlog::info("fake-nxt {}: refusing a connection (fault refuse_s)", o_.name);
      link->abort();
      return accept_next();
    }
    if (f.split || f.delay_ms > 0 || f.drop_prob > 0) {
      LinkFaults lf;
      lf.split_max = f.split;
      lf.delay_ms = f.delay_ms;
      lf.drop_per_write = f.drop_prob;
      lf.drop_per_read = f.drop_prob;
      lf.seed = o_.seed * 31 + connections_;
      link = make_faulty_link(std::move(link), lf, strand_, clock_);
    }
    link_ = std::move(link);
    ++gen_;
    ++connections_;
    decoder_ = MessageDecoder(pc_max_payload);
    pending_.clear();
    brain_.connected();
    read_loop();
    flush();
  }

  void drop(const std::string& reason) {
    if (!link_) return;
    spdlog::debug("fake-nxt {}: link dropped: {}", o_.name, reason);
    ++gen_;
    std::shared_ptr<RobotLink> link = std::move(link_);
    link->abort();
    asio::post(strand_, [link] {});  // destroyed later: we may be inside its handler
    pending_.clear();
    brain_.disconnected();
    accept_next();  // LeJOS: Bluetooth.waitForConnection() again
  }

  void read_loop() {
    if (!link_) return;
    // Weak for the same reason: an in-process link stores the pending read handler.
    link_->async_read_some(buffer_, [weak = weak_from_this(), gen = gen_](Result<std::size_t> r) {
      auto self = weak.lock();
      if (!self) return;
      std::lock_guard lock(self->mutex_);
      if (gen != self->gen_) return;
      if (!r) return self->drop(r.error().message);
      std::vector<std::string> messages;
      auto st = self->decoder_.feed(std::span(self->buffer_.data(), *r), messages);
      for (const auto& m : messages) {
        ++self->received_msgs_;
        self->brain_.receive(m);
        if (gen != self->gen_) return;
      }
      if (!st) {
        // The byte stream is lost; a LeJOS program would see an IOException. Say so, reset.
        spdlog::warn("fake-nxt {}: bad input from the PC: {}", self->o_.name,
                     st.error().describe());
        return self->drop("bad input");
      }
      if (self->decoder_.end_of_stream()) {
        // The PC closed politely: close our side and wait for the next connection.
        self->flush();
        return self->drop("end of stream from the PC");
      }
      self->flush();
      if (gen == self->gen_) self->read_loop();  // flush may have dropped the link (faults)
    });
  }

  // --- time (mutex_ held) ------------------------------------------------------------------
  void tick() {
    if (stopped_) return;
    const auto real = std::max<Clock::real_clock::duration>(clock_.real_duration(o_.step_ms),
                                                            std::chrono::milliseconds(1));
    tick_.expires_after(real);
    tick_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (ec) return;
      std::lock_guard lock(self->mutex_);
      const double now = self->clock_.now_ms();
      while (self->sim_next_ + self->o_.step_ms <= now) {
        self->brain_.step(self->o_.step_ms);  // fixed steps: the same run for the same seed
        self->sim_next_ += self->o_.step_ms;
      }
      const FaultPlan& f = self->o_.faults;
      if (f.drop_after_s > 0 && !self->dropped_after_s_ && now >= f.drop_after_s * 1000 &&
          self->link_) {
        self->dropped_after_s_ = true;
        ++self->fault_drops_;
        self->drop("fault drop_after_s");
      }
      if (f.drop_every_s > 0 && now >= self->next_random_drop_ms_) {
        self->next_random_drop_ms_ = now + self->random_drop_gap_ms();
        if (self->link_) {
          ++self->fault_drops_;
          self->drop("fault drop_every_s");
        }
      }
      self->flush();
      self->tick();
    });
  }

  // --- sending (mutex_ held) ---------------------------------------------------------------
  void write(Bytes bytes) {
    link_->async_write(std::move(bytes), [weak = weak_from_this(), gen = gen_](Status st) {
      auto self = weak.lock();
      if (st || !self) return;
      std::lock_guard lock(self->mutex_);
      if (gen == self->gen_) self->drop(st.error().message);
    });
  }

  // drop_every_s: gaps drawn from an exponential distribution (random moments, mean T).
  double random_drop_gap_ms() {
    const double mean = o_.faults.drop_every_s * 1000;
    if (mean <= 0) return 0;
    return std::exponential_distribution<double>(1 / mean)(fault_rng_);
  }

  Bytes frame(const std::string& text) {
    Bytes bytes;
    (void)encode_message(text, robot_max_payload, bytes);  // robot texts are short ASCII
    return bytes;
  }

  void flush() {
    if (!link_) return;
    for (auto& m : brain_.take_outbox()) pending_.push_back(std::move(m));
    const FaultPlan& f = o_.faults;
    while (link_ && !pending_.empty() && clock_.now_ms() >= stall_until_) {
      std::string text = std::move(pending_.front());
      pending_.pop_front();
      const std::size_t n = ++sent_msgs_;
      if (n == f.eos_at) {
        write(end_of_stream_packet());
        std::shared_ptr<RobotLink> link = link_;
        ++gen_;
        link_.reset();
        link->async_close(50, [link] {});
        pending_.clear();
        brain_.disconnected();
        accept_next();
        return;
      }
      if (n == f.garbage_at) write(Bytes{0x05, 0x00, 0x00, 0x03, 0xFF, 0xFE, 0x80});
      if (n == f.oversize_at) {
        Bytes big{0xA0, 0x0F};  // 4000 bytes: no LeJOS robot sends more than 254 per packet
        big.insert(big.end(), 16, 0x41);
        write(std::move(big));
      }
      if (n == f.unknown_at) write(frame("FLY 1"));
      Bytes bytes = frame(text);
      const bool corrupt =
          n == f.corrupt_at || (f.corrupt_prob > 0 && std::uniform_real_distribution<double>(
                                                          0, 1)(fault_rng_) < f.corrupt_prob);
      if (corrupt && bytes.size() > 4) {
        bytes[4] = 0xFF;  // the first body byte: never valid modified UTF-8
        ++frames_corrupted_;
      }
      if (n == f.truncate_at) {
        bytes.resize(bytes.size() / 2);
        write(std::move(bytes));
        ++fault_drops_;
        return drop("fault truncate_at");
      }
      write(std::move(bytes));
      if (n == f.drop_after_msgs) {
        ++fault_drops_;
        return drop("fault drop_after_msgs");
      }
      if (n == f.stall_after_msgs) stall_until_ = clock_.now_ms() + f.stall_ms;
    }
  }

  asio::strand<asio::io_context::executor_type> strand_;
  const Clock clock_;  // a copy (same timeline): async handlers may outlive the owner's clock
  FakeOptions o_;
  mutable std::mutex mutex_;
  RobotBrain brain_;
  asio::steady_timer tick_;
  double sim_next_;
  std::unique_ptr<LinkListener> listener_;
  std::shared_ptr<RobotLink> link_;
  std::uint64_t gen_ = 0;
  MessageDecoder decoder_;
  std::array<std::uint8_t, 512> buffer_{};
  std::deque<std::string> pending_;
  std::size_t sent_msgs_ = 0, received_msgs_ = 0, connections_ = 0, fault_drops_ = 0,
              frames_corrupted_ = 0;
  std::mt19937_64 fault_rng_;
  double next_random_drop_ms_ = 0;
  double stall_until_ = 0;
  bool stopped_ = false, dropped_after_s_ = false;
};

FakeNxt::FakeNxt(asio::io_context& io, const Clock& clock, FakeOptions options)
    : impl_(std::make_shared<Impl>(io, clock, std::move(options))) {}
FakeNxt::~FakeNxt() { impl_->stop(); }
Result<std::string> FakeNxt::listen(const std::string& url) { return impl_->listen(url); }
void FakeNxt::stop() { impl_->stop(); }
bool FakeNxt::remove_sheet(int key) { return impl_->remove_sheet(key); }
FakeSnapshot FakeNxt::snapshot() const { return impl_->snapshot(); }
std::string FakeNxt::svg() const { return impl_->svg(); }
World FakeNxt::world() const { return impl_->world(); }
const std::string& FakeNxt::name() const { return impl_->name(); }

}  // namespace teamd::nxt
