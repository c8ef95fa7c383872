// Fault injection between agents: every .send (and ask answer) the runtime routes may be
// delayed, overtaken, duplicated or dropped, by `teamd --message-faults SPEC` or a test's
// RuntimeOptions. Used to prove that protocols (the teamwork library's) hold under any timing.
// Thread-safe.
#pragma once

#include <cstdint>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "agent/message.h"
#include "util/expected.h"

namespace teamd {

struct MessageFaultOptions {
  bool enabled = false;
  double delay_min_ms = 0;  // real milliseconds, uniform in [min, max], for every message
  double delay_max_ms = 0;
  double reorder = 0;    // probability a message is held back by a further delay_max (overtaken)
  double duplicate = 0;  // probability it is delivered twice (the copy with its own delay)
  double drop = 0;       // probability it is not delivered (the sender is not told)
  std::uint64_t seed = 1;
};

// "delay=0-50,reorder=0.2,dup=0.1,drop=0.01,seed=7" (each part optional; delay=N is 0-N).
Expected<MessageFaultOptions> parse_message_faults(std::string_view spec);
std::string describe(const MessageFaultOptions& options);

class MessageFaults {
 public:
  explicit MessageFaults(MessageFaultOptions options);

  // The real delays (ms) of the copies of `message` to deliver: empty when it is dropped,
  // one entry normally, two when duplicated.
  std::vector<double> deliveries(const Message& message);

  struct Counts {
    std::uint64_t messages = 0, delayed = 0, reordered = 0, duplicated = 0, dropped = 0;
  };
  Counts counts() const;
  const MessageFaultOptions& options() const { return options_; }

 private:
  double delay();
  bool chance(double p);

  MessageFaultOptions options_;
  mutable std::mutex mutex_;
  std::mt19937_64 random_;
  Counts counts_;
};

}  // namespace teamd
