// The Transport (<teamd/transport.h>) of agents on several hosts through an MQTT broker
// (Eclipse Mosquitto, libmosquitto): topics per host and agent, QoS 1, retained presence
// and a last will per host, exactly-once in-order delivery (reliable_streams.h), TLS and
// username/password. Topics and failure behaviour: docs/distributed.md.
#pragma once

#include <teamd/expected.h>
#include <teamd/transport.h>

#include <memory>
#include <string>

namespace teamd::transport {

struct MqttOptions {
  std::string broker = "mqtt://127.0.0.1:1883";  // mqtt://HOST[:PORT] or mqtts://HOST[:PORT] (TLS)
  std::string mas = "mas";                       // the MAS's name: topics under teamd/MAS/
  std::string username, password;
  std::string cafile, capath, certfile, keyfile;  // TLS: the CA, and a client certificate
  int keepalive_s =
      5;  // (at least 5, libmosquitto's least) a host silent 1.5 times this long is gone (its will)
  int retransmit_ms = 1000;  // what is not acknowledged after this long is sent again
  int connect_timeout_ms = 10000;
};

struct BrokerAddress {
  std::string host;
  int port = 1883;
  bool tls = false;
};
Expected<BrokerAddress> parse_broker_url(const std::string& url);

// Topic names, one place (the ACL in docs/distributed.md follows them).
std::string status_topic(const std::string& mas, const std::string& host);
std::string directory_topic(const std::string& mas, const std::string& host);
std::string inbox_topic(const std::string& mas, const std::string& to_host,
                        const std::string& sender);
std::string ack_topic(const std::string& mas, const std::string& to_host,
                      const std::string& from_host);

std::unique_ptr<Transport> make_mqtt_transport(MqttOptions options);

}  // namespace teamd::transport
