// Test helpers: an io_context running on a background thread, polling waits with a real-time
// budget, and a recorder for everything a RobotSession reports (thread-safe).
#pragma once

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "sanitizer_pace.h"
#include "session/robot_session.h"

namespace teamd::nxt::testing {

class Loop {
 public:
  Loop() : guard_(io.get_executor()), thread_([this] { io.run(); }) {}
  ~Loop() {
    guard_.reset();
    io.stop();
    thread_.join();
  }
  boost::asio::io_context io;

 private:
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_;
  std::thread thread_;
};

template <class Pred>
bool wait_until(Pred pred, int limit_ms = 8000) {
  // A sanitizer build runs slower, and tests pace their clocks down by as much.
  const auto limit =
      std::chrono::milliseconds(limit_ms) * static_cast<int>(teamd::testing::sanitizer_slowdown);
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

struct Recorder {
  mutable std::mutex mutex;
  std::vector<RobotEvent> events;
  std::vector<LinkEvent> links;
  std::map<CommandId, std::vector<CommandOutcome>> outcomes;

  void attach(RobotSession& s) {
    s.on_event([this](const std::string&, const RobotEvent& e) {
      std::lock_guard lock(mutex);
      events.push_back(e);
    });
    s.on_link([this](const LinkEvent& e) {
      std::lock_guard lock(mutex);
      links.push_back(e);
    });
  }
  OutcomeHandler outcome() {
    return [this](const CommandOutcome& o) {
      std::lock_guard lock(mutex);
      outcomes[o.id].push_back(o);
    };
  }
  template <class T>
  std::size_t count() const {
    std::lock_guard lock(mutex);
    std::size_t n = 0;
    for (const auto& e : events) n += std::holds_alternative<T>(e);
    return n;
  }
  std::size_t link_count(LinkState s) const {
    std::lock_guard lock(mutex);
    std::size_t n = 0;
    for (const auto& e : links) n += e.state == s;
    return n;
  }
  std::optional<CommandOutcome> outcome_of(CommandId id) const {
    std::lock_guard lock(mutex);
    auto it = outcomes.find(id);
    if (it == outcomes.end() || it->second.empty()) return std::nullopt;
    return it->second.front();
  }
  std::size_t outcome_count() const {
    std::lock_guard lock(mutex);
    return outcomes.size();
  }
};

}  // namespace teamd::nxt::testing
