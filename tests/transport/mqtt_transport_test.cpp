// The MQTT transport against a real Mosquitto broker on a loopback port: presence, exactly
// once and in order (also across a broker restart), a host gone by its will, runtimes of
// two hosts talking through it, and the documented security set-up (no anonymous client,
// each host publishing only as its own agents).
#ifdef TEAMD_HAVE_MQTT
#include "mqtt_transport.h"

#include <mosquitto.h>

#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

#include "broker_fixture.h"
#include "flaky_proxy.h"
#include "host_fixture.h"
#include "reliable_streams.h"

namespace teamd::transport_testing {
namespace {

using transport::make_mqtt_transport;
using transport::MqttOptions;

struct Collector final : TransportEvents {
  void received(const Envelope& e) override {
    std::lock_guard lock(mutex);
    envelopes.push_back(e);
    changed.notify_all();
  }
  void presence(const HostPresence& p) override {
    std::lock_guard lock(mutex);
    up[p.host] = p.up;
    if (p.up) agents[p.host] = p.agents;
    ended[p.host] = p.ended_status;
    changed.notify_all();
  }
  void lost_to_others(const std::string& by) override {
    std::lock_guard lock(mutex);
    lost_by.push_back(by);
    changed.notify_all();
  }
  void joined_again() override {
    std::lock_guard lock(mutex);
    ++joined;
    changed.notify_all();
  }
  template <typename Pred>
  bool wait(Pred pred, int ms = 10000) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, std::chrono::milliseconds(ms), pred);
  }
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<Envelope> envelopes;
  std::map<std::string, bool> up;
  std::map<std::string, std::vector<std::string>> agents;
  std::map<std::string, int> ended;
  std::vector<std::string> lost_by;  // lost_to_others
  int joined = 0;                    // joined_again
};

MqttOptions options_for(const Broker& broker, const std::string& mas = "t") {
  MqttOptions o;
  o.broker = broker.url();
  o.mas = mas;
  o.keepalive_s = 5;  // libmosquitto's least
  o.retransmit_ms = 300;
  return o;
}

Envelope tell(int i) {
  Envelope e;
  e.from_host = "a";
  e.to_host = "b";
  e.sender = "alice";
  e.receiver = "bob";
  e.performative = "tell";
  e.content = "n(" + std::to_string(i) + ")";
  e.message_id = "mid" + std::to_string(i);
  return e;
}

// Every envelope once, in the order sent.
void expect_exactly_once_in_order(Collector& c, int n) {
  ASSERT_TRUE(c.wait([&] { return c.envelopes.size() >= static_cast<std::size_t>(n); }, 30000))
      << c.envelopes.size() << " of " << n;
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // what a repeat would take
  std::lock_guard lock(c.mutex);
  ASSERT_EQ(c.envelopes.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(c.envelopes[static_cast<std::size_t>(i)].content, "n(" + std::to_string(i) + ")");
}

TEST(MqttTransport, BrokerUrls) {
  auto a = transport::parse_broker_url("mqtt://127.0.0.1:1884");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 1884);
  EXPECT_FALSE(a->tls);
  auto s = transport::parse_broker_url("mqtts://laptop.local");
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->tls);
  EXPECT_EQ(s->port, 8883);
  EXPECT_FALSE(transport::parse_broker_url("http://x:1"));
  EXPECT_FALSE(transport::parse_broker_url("mqtt://x:99999"));
  EXPECT_FALSE(transport::parse_broker_url("mqtt://"));
}

TEST(MqttTransport, HostsSeeEachOtherAndEnvelopesArriveOnceInOrder) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  Collector ca, cb;
  auto a = make_mqtt_transport(options_for(broker));
  auto b = make_mqtt_transport(options_for(broker));
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(b->start("b", {"bob", "bea"}, cb).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  ASSERT_TRUE(cb.wait([&] { return cb.up["a"]; }));
  EXPECT_EQ(ca.agents["b"], (std::vector<std::string>{"bob", "bea"}));
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(a->send(tell(i)).ok());
  expect_exactly_once_in_order(cb, 500);
  EXPECT_FALSE(a->send([] {
                  auto e = tell(0);
                  e.to_host = "nowhere";
                  return e;
                }())
                   .ok());
  b->announce({"bob"});
  EXPECT_TRUE(ca.wait([&] { return ca.agents["b"] == std::vector<std::string>{"bob"}; }));
  b->stop(3);
  ASSERT_TRUE(ca.wait([&] { return !ca.up["b"]; }));
  EXPECT_EQ(ca.ended["b"], 3);  // ended by itself, with its status
  a->stop(0);
}

TEST(MqttTransport, ABrokerRestartLosesNothingAndRepeatsNothing) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  Collector ca, cb;
  auto a = make_mqtt_transport(options_for(broker));
  auto b = make_mqtt_transport(options_for(broker));
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(b->start("b", {"bob"}, cb).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  std::thread sender([&] {
    for (int i = 0; i < 2000; ++i) {
      (void)a->send(tell(i));  // b stays known up to a: its status is not "down"
      if (i % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  broker.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(broker.start());
  sender.join();
  expect_exactly_once_in_order(cb, 2000);
  a->stop(0);
  b->stop(0);
}

TEST(MqttTransport, AHostThatDiesIsGoneForTheOthersByItsWill) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  Collector ca;
  auto a = make_mqtt_transport(options_for(broker));
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  // A raw client as host b: announces itself with the same will teamd sets, then its socket
  // closes without a DISCONNECT (as when its process is killed).
  mosquitto* raw = mosquitto_new("raw-b", true, nullptr);
  const std::string will = "down 99", up = "up 99 bob";
  mosquitto_will_set(raw, "teamd/t/status/b", static_cast<int>(will.size()), will.data(), 1, true);
  ASSERT_EQ(mosquitto_connect(raw, "127.0.0.1", broker.port(), 5), MOSQ_ERR_SUCCESS);
  mosquitto_publish(raw, nullptr, "teamd/t/status/b", static_cast<int>(up.size()), up.data(), 1,
                    true);
  for (int i = 0; i < 20; ++i) mosquitto_loop(raw, 50, 1);
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  ::shutdown(mosquitto_socket(raw), SHUT_RDWR);
  ASSERT_TRUE(ca.wait([&] { return ca.up.count("b") && !ca.up["b"]; }));
  EXPECT_EQ(ca.ended["b"], -1);  // died, not ended
  mosquitto_destroy(raw);
  a->stop(0);
}

// A host cut off long enough to be counted lost (its will) reconnects by itself: the others
// do not take it back as it was; they tell it, it joins again as a new incarnation, and what
// it sent after it was counted lost never arrives (its agents' news of a team that was
// repaired without them), what it sends once back does.
TEST(MqttTransport, AHostCountedLostIsToldWhenItComesBackAndJoinsAgainAsNew) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  FlakyProxy proxy(broker.port());
  Collector ca, cb;
  auto a = make_mqtt_transport(options_for(broker));
  auto through_proxy = options_for(broker);
  through_proxy.broker = proxy.url();
  auto b = make_mqtt_transport(through_proxy);
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(b->start("b", {"bob"}, cb).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  ASSERT_TRUE(cb.wait([&] { return cb.up["a"]; }));
  auto from_b = [](int i) {
    Envelope e = tell(i);
    e.from_host = "b";
    e.to_host = "a";
    e.sender = "bob";
    e.receiver = "alice";
    return e;
  };
  ASSERT_TRUE(b->send(from_b(0)).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.envelopes.size() == 1; }));
  proxy.cut();  // the broker closes b's session: its will; b reconnects after a second or two
  ASSERT_TRUE(ca.wait([&] { return !ca.up["b"]; }));
  EXPECT_FALSE(a->send(tell(1)).ok());   // b is gone for a
  ASSERT_TRUE(b->send(from_b(1)).ok());  // b does not know yet: queued, sent on reconnection
  ASSERT_TRUE(cb.wait([&] { return !cb.lost_by.empty(); }, 15000)) << "b was never told";
  EXPECT_EQ(cb.lost_by, (std::vector<std::string>{"a"}));
  EXPECT_TRUE(b->send(from_b(2)).ok());  // counted lost there: dropped
  ASSERT_TRUE(cb.wait([&] { return cb.joined == 1; }, 10000));
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  EXPECT_EQ(ca.agents["b"], (std::vector<std::string>{"bob"}));
  ASSERT_TRUE(b->send(from_b(3)).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.envelopes.size() >= 2; }));
  auto to_b = tell(4);
  ASSERT_TRUE(a->send(to_b).ok());
  ASSERT_TRUE(cb.wait([&] { return cb.envelopes.size() == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // what a re-send would take
  {
    std::lock_guard lock(ca.mutex);
    ASSERT_EQ(ca.envelopes.size(), 2u);
    EXPECT_EQ(ca.envelopes[0].content, "n(0)");
    EXPECT_EQ(ca.envelopes[1].content, "n(3)");
  }
  EXPECT_EQ(cb.envelopes[0].content, "n(4)");
  EXPECT_EQ(cb.lost_by.size(), 1u);
  EXPECT_EQ(proxy.connections(), 3);  // the first, after the cut, as the new incarnation
  a->stop(0);
  b->stop(0);
}

TEST(MqttTransport, AHostStartedBeforeTheBrokerConnectsWhenItComesUp) {
  Broker broker;
  Collector ca;
  auto a = make_mqtt_transport(options_for(broker));
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    broker.start();
  });
  auto started = a->start("a", {"alice"}, ca);
  later.join();
  EXPECT_TRUE(started.ok()) << started.error().message;
  a->stop(0);
}

TEST(MqttTransport, ABrokerThatRefusesTheHostEndsItsStartAtOnce) {
  Broker broker("allow_anonymous false\n");
  ASSERT_TRUE(broker.start());
  Collector ca;
  auto a = make_mqtt_transport(options_for(broker));
  const auto t0 = std::chrono::steady_clock::now();
  auto started = a->start("a", {"alice"}, ca);
  ASSERT_FALSE(started.ok());
  EXPECT_NE(started.error().message.find("refused"), std::string::npos) << started.error().message;
  EXPECT_LT(std::chrono::steady_clock::now() - t0,
            std::chrono::seconds(5));  // not the 10 s timeout
}

TEST(MqttTransport, RuntimesOnTwoHostsTalkThroughTheBroker) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  Host a("a", make_mqtt_transport(options_for(broker))),
      b("b", make_mqtt_transport(options_for(broker)));
  a.agent("alice",
          "!go.\n+!go <- .send(bob, askOne, value(X), value(V)); .print(one(V)); .send(bob, tell, "
          "bye).\n"
          "+ok <- .stopMAS(0, 4).\n");
  b.agent("bob", "value(42).\n+bye[source(S)] <- .print(bye(S)); .send(S, tell, ok).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(a.status, 4) << a.dump();
  EXPECT_EQ(b.status, 4) << b.dump();
  EXPECT_TRUE(a.printed("[alice] one(42)")) << a.dump();
  EXPECT_TRUE(b.printed("[bob] bye(alice)")) << b.dump();
}

// A test CA and the broker's certificate for 127.0.0.1, in folder d.
bool make_test_certificates(const std::string& d) {
  std::ofstream(d + "/san.ext") << "subjectAltName=IP:127.0.0.1\n";
  const std::string make =
      "cd " + d +
      " && openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.crt -days 2 -subj "
      "/CN=teamd-test-ca"
      " && openssl req -newkey rsa:2048 -nodes -keyout server.key -out server.csr -subj "
      "/CN=127.0.0.1"
      " && openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -out "
      "server.crt -days 2"
      " -extfile san.ext && chmod 644 server.key";  // the broker reads it as its own user
  return std::system((make + " >/dev/null 2>&1").c_str()) == 0;
}

// TLS (mqtts://): a broker certificate signed by a test CA; a host that trusts the CA talks,
// one in plain text is refused.
TEST(MqttTransport, OverTlsWithTheBrokersCertificate) {
  Broker probe;  // its folder holds the certificates
  const std::string d = probe.dir().string();
  if (!make_test_certificates(d)) GTEST_SKIP() << "openssl could not make the certificates";
  Broker broker("allow_anonymous true\ncafile " + d + "/ca.crt\ncertfile " + d +
                "/server.crt\nkeyfile " + d + "/server.key\n");
  ASSERT_TRUE(broker.start());
  auto tls = [&] {
    MqttOptions o = options_for(broker);
    o.broker = "mqtts://127.0.0.1:" + std::to_string(broker.port());
    o.cafile = d + "/ca.crt";
    return o;
  };
  Collector ca, cb, cx;
  auto plain = options_for(broker);
  plain.connect_timeout_ms = 1500;
  EXPECT_FALSE(make_mqtt_transport(plain)->start("x", {"mallory"}, cx).ok());
  auto a = make_mqtt_transport(tls());
  auto b = make_mqtt_transport(tls());
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(b->start("b", {"bob"}, cb).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(a->send(tell(i)).ok());
  expect_exactly_once_in_order(cb, 50);
  a->stop(0);
  b->stop(0);
}

// Over TLS, a host whose connection is cut reconnects by itself too (and, counted lost,
// is told and joins again as new).
TEST(MqttTransport, OverTlsAHostCutOffReconnects) {
  Broker probe;
  const std::string d = probe.dir().string();
  if (!make_test_certificates(d)) GTEST_SKIP() << "openssl could not make the certificates";
  Broker broker("allow_anonymous true\ncafile " + d + "/ca.crt\ncertfile " + d +
                "/server.crt\nkeyfile " + d + "/server.key\n");
  ASSERT_TRUE(broker.start());
  FlakyProxy proxy(broker.port());
  auto tls = [&](int port) {
    MqttOptions o = options_for(broker);
    o.broker = "mqtts://127.0.0.1:" + std::to_string(port);
    o.cafile = d + "/ca.crt";
    return o;
  };
  Collector ca, cb;
  auto a = make_mqtt_transport(tls(broker.port()));
  auto b = make_mqtt_transport(tls(proxy.port()));
  {
    auto started = a->start("a", {"alice"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  {
    auto started = b->start("b", {"bob"}, cb);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  proxy.cut();
  ASSERT_TRUE(ca.wait([&] { return !ca.up["b"]; }));
  EXPECT_TRUE(cb.wait([&] { return cb.joined == 1; }, 15000))
      << proxy.connections() << " connections through the proxy";
  EXPECT_TRUE(ca.wait([&] { return ca.up["b"]; }));
  ASSERT_TRUE(a->send(tell(1)).ok());
  EXPECT_TRUE(cb.wait([&] { return cb.envelopes.size() == 1; }));
  a->stop(0);
  b->stop(0);
}

// The set-up of docs/distributed.md: users and passwords, and an ACL by which each host
// writes its own status and acknowledgements and messages only as its own agents.
// The ACL of docs/distributed.md, as the page gives it (for the MAS rescue).
std::string documented_acl() {
  std::ifstream in(std::string(TEAMD_SOURCE_DIR) + "/docs/distributed.md");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string marker = "`/etc/mosquitto/teamd.acl` (for the MAS `rescue`):\n\n```\n";
  const auto from = page.find(marker);
  if (from == std::string::npos) return "";
  const auto begin = from + marker.size();
  return page.substr(begin, page.find("```", begin) - begin);
}

std::string secure_config(const Broker& broker) {
  const std::string passwd = broker.file("passwd"), acl = broker.file("acl");
  std::ofstream(passwd) << "";
  for (const char* user : {"base", "pi1"}) {
    const std::string cmd =
        "mosquitto_passwd -b " + passwd + " " + user + " secret-" + user + " 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) return "";
  }
  const std::string rules = documented_acl();
  if (rules.find("pattern read teamd/rescue/status/+") == std::string::npos) return "";
  std::ofstream(acl) << rules;
  return "allow_anonymous false\npassword_file " + passwd + "\nacl_file " + acl + "\n";
}

TEST(MqttTransport, WithTheDocumentedAclAHostSpeaksOnlyForItsOwnAgents) {
  Broker probe;  // its folder holds the files the real one is configured with
  const std::string config = secure_config(probe);
  ASSERT_FALSE(config.empty()) << "mosquitto_passwd failed, or no ACL in docs/distributed.md";
  Broker broker(config);
  ASSERT_TRUE(broker.start());
  auto as = [&](const std::string& user) {
    MqttOptions o = options_for(broker, "rescue");
    o.username = user;
    o.password = "secret-" + user;
    o.connect_timeout_ms = 3000;
    return o;
  };
  Collector ca, cb, cx;
  auto anon_options = options_for(broker, "rescue");
  anon_options.connect_timeout_ms = 1500;
  EXPECT_FALSE(make_mqtt_transport(anon_options)->start("x", {"mallory"}, cx).ok());
  auto a = make_mqtt_transport(as("base"));
  auto b = make_mqtt_transport(as("pi1"));
  {
    auto started = a->start("base", {"rescuer"}, ca);
    ASSERT_TRUE(started.ok()) << started.error().message;
  }
  ASSERT_TRUE(b->start("pi1", {"doctor1"}, cb).ok());
  ASSERT_TRUE(ca.wait([&] { return ca.up["pi1"]; }));
  ASSERT_TRUE(cb.wait([&] { return cb.up["base"]; }));
  Envelope e = tell(1);
  e.from_host = "base";
  e.to_host = "pi1";
  e.sender = "rescuer";
  e.receiver = "doctor1";
  ASSERT_TRUE(a->send(e).ok());  // as rescuer, base's agent: allowed
  ASSERT_TRUE(cb.wait([&] { return cb.envelopes.size() == 1; }));
  a->stop(0, 0);
  b->stop(0, 0);
  // The broker itself: user base's client publishing as doctor1 (pi1's agent) reaches no
  // one; as rescuer it does.
  struct Seen {
    std::mutex mutex;
    std::vector<std::string> topics;
  } seen;
  mosquitto* listener = mosquitto_new("listen-b", true, &seen);
  mosquitto_username_pw_set(listener, "pi1", "secret-pi1");
  mosquitto_message_callback_set(listener, [](mosquitto*, void* self, const mosquitto_message* m) {
    auto* s2 = static_cast<Seen*>(self);
    std::lock_guard lock(s2->mutex);
    s2->topics.push_back(m->topic);
  });
  ASSERT_EQ(mosquitto_connect(listener, "127.0.0.1", broker.port(), 5), MOSQ_ERR_SUCCESS);
  mosquitto_subscribe(listener, nullptr, "teamd/rescue/host/pi1/#", 1);
  mosquitto* forger = mosquitto_new("forge-a", true, nullptr);
  mosquitto_username_pw_set(forger, "base", "secret-base");
  ASSERT_EQ(mosquitto_connect(forger, "127.0.0.1", broker.port(), 5), MOSQ_ERR_SUCCESS);
  for (int i = 0; i < 10; ++i) mosquitto_loop(listener, 20, 1), mosquitto_loop(forger, 20, 1);
  mosquitto_publish(forger, nullptr, "teamd/rescue/host/pi1/in/doctor1", 6, "forged", 1, false);
  mosquitto_publish(forger, nullptr, "teamd/rescue/host/pi1/in/rescuer", 4, "real", 1, false);
  for (int i = 0; i < 40; ++i) mosquitto_loop(listener, 25, 1), mosquitto_loop(forger, 25, 1);
  {
    std::lock_guard lock(seen.mutex);
    EXPECT_EQ(seen.topics, (std::vector<std::string>{"teamd/rescue/host/pi1/in/rescuer"}));
  }
  mosquitto_destroy(forger);
  mosquitto_destroy(listener);
}

}  // namespace
}  // namespace teamd::transport_testing
#endif
