// Outstanding commands, the send window, completion exactly once.
#include "session/outbound_queue.h"

namespace teamd::nxt {

void OutboundQueue::add(CommandId id, Command command, OutcomeHandler handler) {
  entries_.emplace(id, Entry{std::move(command), std::move(handler)});
}

void OutboundQueue::new_link() {
  in_flight_ = 0;
  for (auto& [id, e] : entries_) {
    e.acked_on_link = false;
    if (!keep_sent_) e.sent_on_link = false;
  }
}

std::vector<OutboundQueue::ToSend> OutboundQueue::take_sendable(
    const std::function<std::size_t(CommandId, const Command&)>& wire_bytes) {
  std::vector<ToSend> out;
  for (auto& [id, e] : entries_) {
    if (e.sent_on_link) continue;
    const std::size_t bytes = wire_bytes(id, e.command);
    if (in_flight_ > 0 && in_flight_ + bytes > window_) break;  // keep order: no overtaking
    e.sent_on_link = true;
    if (e.ever_sent) ++resends_;
    e.ever_sent = true;
    e.bytes = bytes;
    in_flight_ += bytes;
    out.push_back({id, e.command});
  }
  return out;
}

void OutboundQueue::release(Entry& e) {
  if (e.sent_on_link && !e.acked_on_link) {
    in_flight_ -= std::min(in_flight_, e.bytes);
  }
  e.acked_on_link = true;
}

void OutboundQueue::on_ack(CommandId id) {
  auto it = entries_.find(id);
  if (it == entries_.end()) return;
  release(it->second);
  it->second.ever_acked = true;
}

std::optional<OutboundQueue::Completed> OutboundQueue::complete(CommandId id, bool ok,
                                                                std::string reason) {
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  release(it->second);
  Completed c{std::move(it->second.handler),
              CommandOutcome{id, std::move(it->second.command), ok, std::move(reason)}};
  entries_.erase(it);
  return c;
}

std::vector<OutboundQueue::Completed> OutboundQueue::fail_acknowledged(const std::string& reason) {
  std::vector<CommandId> ids;
  for (auto& [id, e] : entries_) {
    if (e.ever_acked) ids.push_back(id);
  }
  std::vector<Completed> out;
  for (auto id : ids) out.push_back(*complete(id, false, reason));
  return out;
}

std::vector<OutboundQueue::Completed> OutboundQueue::fail_all(const std::string& reason) {
  std::vector<CommandId> ids;
  for (auto& [id, e] : entries_) ids.push_back(id);
  std::vector<Completed> out;
  for (auto id : ids) out.push_back(*complete(id, false, reason));
  return out;
}

std::optional<CommandId> OutboundQueue::oldest_sent(CommandKind kind) const {
  for (const auto& [id, e] : entries_) {
    if (e.ever_sent && e.command.kind == kind) return id;
  }
  return std::nullopt;
}

}  // namespace teamd::nxt
