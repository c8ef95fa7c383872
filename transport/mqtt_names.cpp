// The broker's URL and the topic names of a MAS (transport/mqtt_transport.h): one place, as
// the ACL in docs/distributed.md follows them.
#include <charconv>

#include "mqtt_transport.h"

namespace teamd::transport {

Expected<BrokerAddress> parse_broker_url(const std::string& url) {
  BrokerAddress a;
  std::string rest = url;
  if (rest.rfind("mqtts://", 0) == 0) {
    a.tls = true;
    a.port = 8883;
    rest = rest.substr(8);
  } else if (rest.rfind("mqtt://", 0) == 0) {
    rest = rest.substr(7);
  } else if (rest.rfind("tcp://", 0) == 0) {
    rest = rest.substr(6);
  } else if (rest.find("://") != std::string::npos) {
    return Error{"broker " + url + ": the URL is mqtt://HOST[:PORT] or mqtts://HOST[:PORT]"};
  }
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  const auto colon = rest.rfind(':');
  if (colon != std::string::npos && rest.find(']') == std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    int p = 0;
    auto [ptr, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
    if (ec != std::errc() || ptr != port.data() + port.size() || p < 1 || p > 65535)
      return Error{"broker " + url + ": bad port '" + port + "'"};
    a.port = p;
    rest = rest.substr(0, colon);
  }
  if (rest.empty()) return Error{"broker " + url + ": no host"};
  a.host = rest;
  return a;
}

std::string status_topic(const std::string& mas, const std::string& host) {
  return "teamd/" + mas + "/status/" + host;
}
std::string inbox_topic(const std::string& mas, const std::string& to_host,
                        const std::string& sender) {
  return "teamd/" + mas + "/host/" + to_host + "/in/" + sender;
}
std::string directory_topic(const std::string& mas, const std::string& host) {
  return "teamd/" + mas + "/df/" + host;
}
std::string ack_topic(const std::string& mas, const std::string& to_host,
                      const std::string& from_host) {
  return "teamd/" + mas + "/host/" + to_host + "/ack/" + from_host;
}

}  // namespace teamd::transport
