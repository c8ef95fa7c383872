// The web inspector (`teamd --inspect`, docs/inspector.md): HTTP and WebSocket on the
// runtime's io_context (Boost.Beast), serving the page compiled into the binary and live
// JSON snapshots of the MAS, minds, the team and the robots; controls with --inspect-control.
#pragma once

#include <teamd/expected.h>
#include <teamd/robot_status.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace teamd {
class Runtime;
}

namespace teamd::inspector {

struct InspectorOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3272;  // 0: any free port (InspectorServer::port() says which)
  std::string token;          // when set, every request must carry it (?token=T or a header)
  bool control = false;       // pause / step / resume allowed
  double period_ms = 250;     // how often snapshots go out
  // Per client, the bytes of one message being written plus the latest of each kind
  // waiting: older ones are replaced (coalesced), never queued.
  std::size_t max_message_bytes = std::size_t{8} << 20;
};

// "[[HOST:]PORT]": "" is 127.0.0.1:3272, "8080" 127.0.0.1:8080, "0.0.0.0:80". Errors say why.
Expected<InspectorOptions> parse_inspect_address(std::string_view text, InspectorOptions base = {});
// Whether `host` is a loopback address (127.0.0.0/8, ::1, localhost).
bool is_loopback_host(const std::string& host);

// What each connected client is owed (tests: a client that never reads stays bounded).
struct ClientStats {
  std::size_t pending_bytes = 0;  // waiting to be written, the one being written included
  std::size_t sent = 0, coalesced = 0;
};

class InspectorServer {
 public:
  using RobotSource = std::function<std::vector<nxt::RobotStatus>()>;
  // Attaches an Inspection to `runtime` (create before run(), destroy after it returns).
  InspectorServer(Runtime& runtime, InspectorOptions options, RobotSource robots = {});
  ~InspectorServer();
  InspectorServer(const InspectorServer&) = delete;
  InspectorServer& operator=(const InspectorServer&) = delete;

  // Binds and listens. Refused: a non-loopback host without a token; a port in use.
  Expected<bool> start();
  std::uint16_t port() const;
  std::string url() const;                   // http://HOST:PORT/ (with ?token=T)
  std::vector<ClientStats> clients() const;  // any thread
  // After Runtime::run() has returned: tells the connected pages how the MAS ended (its exit
  // status) and gives their sockets up to `linger_ms` to take it.
  void finish(int status, double linger_ms = 300);

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace teamd::inspector
