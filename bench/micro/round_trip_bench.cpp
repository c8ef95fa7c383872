// Round trip bridge -> fake NXT -> bridge: RobotSession::command() until its outcome, one
// command at a time, over the in-process link (mem://) and loopback TCP, both profiles'
// framing (teamd). The command is `REMOVE 999` (a sheet the fake never had): the fake
// answers it at once with FAIL, so the time is the wire, the codecs, both strands and the
// fake's parser, not simulated driving. Reports p50/p99/max in microseconds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "fake/fake_nxt.h"
#include "session/robot_session.h"

namespace {

using namespace teamd::nxt;

class Rig {
 public:
  explicit Rig(const std::string& listen) : guard_(io_.get_executor()) {
    for (int i = 0; i < 2; ++i) threads_.emplace_back([this] { io_.run(); });
    FakeOptions fo;
    fo.role = RobotRole::rescuer;
    fo.name = "Bench";
    fake_ = std::make_unique<FakeNxt>(io_, clock_, fo);
    auto url = fake_->listen(listen);
    if (!url) return;
    SessionOptions so;
    so.name = "Bench";
    so.url = *url;
    session_ = std::make_unique<RobotSession>(io_, clock_, so);
    std::mutex m;
    std::condition_variable cv;
    bool up = false;
    session_->on_link([&](const LinkEvent& e) {
      if (e.state != LinkState::connected) return;
      std::lock_guard lock(m);
      up = true;
      cv.notify_all();
    });
    session_->start();
    std::unique_lock lock(m);
    ok_ = cv.wait_for(lock, std::chrono::seconds(10), [&] { return up; });
    session_->on_link({});
  }
  ~Rig() {
    if (session_) {
      std::mutex m;
      std::condition_variable cv;
      bool closed = false;
      session_->stop([&] {
        std::lock_guard lock(m);
        closed = true;
        cv.notify_all();
      });
      std::unique_lock lock(m);
      cv.wait_for(lock, std::chrono::seconds(2), [&] { return closed; });
    }
    if (fake_) fake_->stop();
    guard_.reset();
    io_.stop();
    for (auto& t : threads_) t.join();
  }
  bool ok() const { return ok_; }

  // One command, waited for; returns the real time it took.
  std::chrono::nanoseconds round_trip() {
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    const auto t0 = std::chrono::steady_clock::now();
    session_->command(Command::remove_sheet(999), [&](const CommandOutcome&) {
      std::lock_guard lock(m);
      done = true;
      cv.notify_all();
    });
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return done; });
    return std::chrono::steady_clock::now() - t0;
  }

 private:
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_;
  std::vector<std::thread> threads_;
  teamd::Clock clock_{1.0};
  std::unique_ptr<FakeNxt> fake_;
  std::unique_ptr<RobotSession> session_;
  bool ok_ = false;
};

void round_trip(benchmark::State& state, const std::string& listen) {
  Rig rig(listen);
  if (!rig.ok()) {
    state.SkipWithError("the session did not connect");
    return;
  }
  std::vector<double> us;
  for (auto _ : state)
    us.push_back(std::chrono::duration<double, std::micro>(rig.round_trip()).count());
  std::sort(us.begin(), us.end());
  auto pct = [&](double p) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(p * us.size()))];
  };
  state.counters["p50_us"] = pct(0.50);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
}

void BM_RoundTripMemory(benchmark::State& state) { round_trip(state, "mem://bench-rt"); }
BENCHMARK(BM_RoundTripMemory)->Iterations(3000)->Unit(benchmark::kMicrosecond);

void BM_RoundTripTcp(benchmark::State& state) { round_trip(state, "tcp://127.0.0.1:0"); }
BENCHMARK(BM_RoundTripTcp)->Iterations(3000)->Unit(benchmark::kMicrosecond);

}  // namespace
