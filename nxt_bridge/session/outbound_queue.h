// The commands a session owes a robot: kept in submission order across reconnects, sent
// within a byte window (the robot's 256-byte receive buffer), completed exactly once by the
// robot's DONE/FAIL. After a reconnect every outstanding command is sent again; the robot
// remembers ids it has seen, so a resend never makes it act twice. Not thread-safe: the
// session's strand owns it.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "session/session_types.h"

namespace teamd::nxt {

class OutboundQueue {
 public:
  explicit OutboundQueue(std::size_t max_in_flight_bytes) : window_(max_in_flight_bytes) {}

  void add(CommandId id, Command command, OutcomeHandler handler);

  // A new link: nothing is in flight on it yet; everything outstanding goes out again.
  void new_link();

  // Commands to send now, in order, while the window has room (one always goes if nothing is
  // in flight). `wire_bytes` is the command's size on the link, used for the window.
  struct ToSend {
    CommandId id;
    Command command;
  };
  std::vector<ToSend> take_sendable(
      const std::function<std::size_t(CommandId, const Command&)>& wire_bytes);

  void on_ack(CommandId id);
  // Completes `id`; the caller runs the returned outcome's handler. nullopt: unknown id (a
  // duplicate from a resend, already completed).
  struct Completed {
    OutcomeHandler handler;
    CommandOutcome outcome;
  };
  std::optional<Completed> complete(CommandId id, bool ok, std::string reason);
  // Commands acknowledged by a robot that has since restarted (its memory of them is gone).
  std::vector<Completed> fail_acknowledged(const std::string& reason);
  std::vector<Completed> fail_all(const std::string& reason);

  // The oldest outstanding command of `kind` that was sent (legacy `done` -> oldest goto).
  std::optional<CommandId> oldest_sent(CommandKind kind) const;
  // Legacy robots cannot be asked again: after a reconnect, sent commands stay sent.
  void keep_sent_across_links(bool keep) { keep_sent_ = keep; }

  std::size_t size() const { return entries_.size(); }
  std::size_t in_flight_bytes() const { return in_flight_; }
  std::size_t resends() const { return resends_; }

 private:
  struct Entry {
    Command command;
    OutcomeHandler handler;
    bool sent_on_link = false;   // sent on the current link
    bool acked_on_link = false;  // acknowledged on the current link
    bool ever_sent = false;
    bool ever_acked = false;
    std::size_t bytes = 0;  // counted in in_flight_ while sent and not acked
  };
  void release(Entry& e);

  std::size_t window_;
  std::size_t in_flight_ = 0;
  std::size_t resends_ = 0;
  bool keep_sent_ = false;
  std::map<CommandId, Entry> entries_;  // ids grow, so map order is submission order
};

}  // namespace teamd::nxt
