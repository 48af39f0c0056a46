// The client library against FakePerceptd over TCP on 127.0.0.1: hello,
// frames on both wires, replies and errors, ping, reconnection.

#include <gtest/gtest.h>

#include <google/protobuf/util/message_differencer.h>

#include "client/client.hpp"
#include "client/udp_receiver.hpp"
#include "frame_compare.hpp"
#include "support/fake_perceptd.hpp"
#include "support/random_frame.hpp"

namespace percept::client {
namespace {

using namespace std::chrono_literals;
using google::protobuf::util::MessageDifferencer;
using testing::FakePerceptd;
using testing::FakePerceptdLog;

ClientOptions options_for(const FakePerceptd& server, Wire wire) {
  ClientOptions o;
  o.server = {"127.0.0.1", wire == Wire::kProto ? server.proto_port() : server.text_port()};
  o.wire = wire;
  o.backoff_min_s = 0.02;
  o.backoff_max_s = 0.1;
  return o;
}

Client connected_client(const FakePerceptd& server, Wire wire) {
  Client c(options_for(server, wire));
  auto hello = c.connect(2s);
  EXPECT_TRUE(hello.ok()) << hello.error().code << ": " << hello.error().message;
  return c;
}

testing::FakePerceptdOptions fake_options(std::uint32_t robot_id, Micros clock_offset_us, std::string head_token) {
  testing::FakePerceptdOptions o;
  o.robot_id = robot_id;
  o.clock_offset_us = clock_offset_us;
  o.head_token = std::move(head_token);
  return o;
}

std::size_t subscribes(const FakePerceptdLog& log) {
  std::size_t n = 0;
  for (const auto& c : log.commands) n += c.has_subscribe();
  return n;
}

TEST(ClientTcp, ReadsTheHelloOnBothWires) {
  FakePerceptd server(fake_options(7, 0, ""));
  for (Wire wire : {Wire::kProto, Wire::kText}) {
    Client c = connected_client(server, wire);
    EXPECT_TRUE(c.connected());
    EXPECT_EQ(c.hello().service(), "perceptd");
    EXPECT_EQ(c.hello().robot_id(), 7u);
    EXPECT_EQ(c.hello().protocol(), v1::PROTOCOL_VERSION_CURRENT);
    EXPECT_EQ(c.hello().formats_size(), 3);
  }
}

TEST(ClientTcp, ConnectFailsWhenNothingListens) {
  std::uint16_t port = 0;
  {
    FakePerceptd gone;
    port = gone.proto_port();
  }
  ClientOptions o;
  o.server = {"127.0.0.1", port};
  o.reconnect = false;
  Client c(o);
  auto hello = c.connect(1s);
  ASSERT_FALSE(hello.ok());
  EXPECT_EQ(hello.error().code, "connect_failed");
  EXPECT_FALSE(c.connected());
}

TEST(ClientTcp, BothWiresDecodeToTheSameFrames) {
  FakePerceptd server;
  Client proto = connected_client(server, Wire::kProto);
  Client grouped = connected_client(server, Wire::kText);
  Client literal = connected_client(server, Wire::kText);
  v1::Subscribe lit;
  lit.set_format(v1::SEXP_LITERAL);
  ASSERT_TRUE(literal.subscribe(lit).ok());
  for (std::uint64_t seed = 10; seed < 15; ++seed) {
    const auto sent = testing::random_frame(seed);
    const Micros before = monotonic_now_us();
    server.publish(sent);
    auto p = proto.next_frame(2s), g = grouped.next_frame(2s), l = literal.next_frame(2s);
    const Micros after = monotonic_now_us();
    ASSERT_TRUE(p && g && l) << "frame " << seed;
    EXPECT_TRUE(MessageDifferencer::Equals(*p, sent));
    EXPECT_EQ(testing::frame_differences(*p, *g), "");
    EXPECT_EQ(testing::frame_differences(*p, *l), "");
    EXPECT_GE(proto.last_receipt_us(), before);
    EXPECT_LE(proto.last_receipt_us(), after);
  }
  EXPECT_EQ(proto.stats().frames, 5u);
  EXPECT_EQ(grouped.stats().bad_messages, 0u);
}

TEST(ClientTcp, SubscriptionMeansTheSameOnBothWires) {
  FakePerceptd server;
  v1::Subscribe s;
  s.add_kinds(v1::BALL);
  s.add_kinds(v1::GOAL);
  s.set_free_space(true);
  s.set_max_rate_hz(12.5);
  s.set_paper_keys_only(true);
  for (Wire wire : {Wire::kProto, Wire::kText}) {
    Client c = connected_client(server, wire);
    auto ack = c.subscribe(s);
    ASSERT_TRUE(ack.ok()) << ack.error().message;
    EXPECT_EQ(ack.value().command(), "subscribe");
  }
  const auto log = server.log();
  ASSERT_EQ(log.commands.size(), 2u);
  EXPECT_TRUE(MessageDifferencer::Equals(log.commands[0].subscribe(), s));
  EXPECT_TRUE(MessageDifferencer::Equals(log.commands[1].subscribe(), s));
}

TEST(ClientTcp, ServerErrorsComeBackAsValues) {
  FakePerceptd server(fake_options(3, 0, "s3cret"));
  for (Wire wire : {Wire::kProto, Wire::kText}) {
    Client c = connected_client(server, wire);
    auto refused = c.head(10, 20);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, "bad_token");
    EXPECT_EQ(refused.error().message, "the head command's token is not net.head_token");
    auto ok = c.head(10, 20, "s3cret");
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok.value().command(), "head");
    EXPECT_TRUE(c.unsubscribe().ok());
    EXPECT_TRUE(c.connected());  // an error leaves the connection up
  }
  const auto log = server.log();
  ASSERT_EQ(log.commands.size(), 6u);
  EXPECT_FLOAT_EQ(log.commands[4].head().pan_deg(), 10);
  EXPECT_EQ(log.commands[4].head().token(), "s3cret");
}

TEST(ClientTcp, UnaskedRepliesAndBadLinesAreSurfaced) {
  FakePerceptd server;
  Client c = connected_client(server, Wire::kText);
  server.send_text_line("(error too_many_clients \"at net.max_clients\")");
  server.send_text_line("(frame 1 (see");
  server.publish(testing::random_frame(3));
  auto first = c.next_message(2s);
  ASSERT_TRUE(first && first->has_error());
  EXPECT_EQ(first->error().code(), "too_many_clients");
  auto frame = c.next_frame(2s);  // the broken line is skipped and counted
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->frame_number(), testing::random_frame(3).frame_number());
  EXPECT_EQ(c.stats().bad_messages, 1u);
  ASSERT_TRUE(c.last_error());
  EXPECT_EQ(c.last_error()->code, "unterminated_list");
}

TEST(ClientTcp, FramesThatArriveDuringACommandAreKept) {
  FakePerceptd server;
  Client c = connected_client(server, Wire::kProto);
  server.publish(testing::random_frame(1));
  server.publish(testing::random_frame(2));
  ASSERT_TRUE(c.ping().ok());  // its pong comes after both frames
  EXPECT_EQ(c.stats().frames, 2u);
  auto a = c.next_frame(0s), b = c.next_frame(0s);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->frame_number(), testing::random_frame(1).frame_number());
  EXPECT_EQ(b->frame_number(), testing::random_frame(2).frame_number());
  EXPECT_FALSE(c.next_frame(0s));
}

TEST(ClientTcp, PingGivesRoundTripAndClockOffset) {
  constexpr Micros kOffset = 5'000'000;
  FakePerceptd server(fake_options(3, kOffset, ""));
  for (Wire wire : {Wire::kProto, Wire::kText}) {
    Client c = connected_client(server, wire);
    auto first = c.ping();
    auto second = c.ping();
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_NE(first.value().nonce, second.value().nonce);
    const auto& r = second.value();
    EXPECT_GE(r.rtt_us, 0);
    EXPECT_LT(r.rtt_us, 1'000'000);
    // The server's clock is ours plus kOffset, read somewhere inside the round trip.
    EXPECT_LE(std::abs(r.offset_us - kOffset), r.rtt_us / 2 + 1);
  }
}

// Drives `c` until the server has seen `n` subscribes or 5 s pass.
bool drive_until_subscribes(Client& c, FakePerceptd& server, std::size_t n) {
  for (int i = 0; i < 100 && subscribes(server.log()) < n; ++i) c.next_frame(50ms);
  return subscribes(server.log()) >= n;
}

TEST(ClientTcp, ReconnectsAndSubscribesAgain) {
  FakePerceptd server;
  for (Wire wire : {Wire::kProto, Wire::kText}) {
    Client c = connected_client(server, wire);
    v1::Subscribe s;
    s.add_kinds(v1::BALL);
    ASSERT_TRUE(c.subscribe(s).ok());
    const std::size_t before = subscribes(server.log());
    server.close_all();
    EXPECT_FALSE(c.next_frame(200ms));  // gone: attempts are refused meanwhile
    EXPECT_FALSE(c.connected());
    EXPECT_EQ(c.stats().disconnects, 1u);
    server.reopen();
    ASSERT_TRUE(drive_until_subscribes(c, server, before + 1));
    const auto log = server.log();
    EXPECT_TRUE(MessageDifferencer::Equals(log.commands.back().subscribe(), s));
    server.publish(testing::random_frame(8));
    auto frame = c.next_frame(2s);
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->frame_number(), testing::random_frame(8).frame_number());
    EXPECT_EQ(c.stats().reconnects, 1u);
    EXPECT_EQ(c.stats().connects, 2u);
  }
}

TEST(ClientTcp, StaysDownWithoutReconnect) {
  FakePerceptd server;
  auto o = options_for(server, Wire::kProto);
  o.reconnect = false;
  Client c(o);
  ASSERT_TRUE(c.connect(2s).ok());
  server.close_all();
  server.reopen();
  EXPECT_FALSE(c.next_frame(300ms));
  EXPECT_FALSE(c.connected());
  EXPECT_EQ(c.stats().reconnects, 0u);
  EXPECT_EQ(server.log().accepted, 1u);
  ASSERT_TRUE(c.last_error());
  EXPECT_EQ(c.last_error()->code, "disconnected");
}

TEST(ClientTcp, UdpSubscriptionOverTcpIsRenewed) {
  FakePerceptd server;
  auto rx = UdpReceiver::open_unicast(0, "127.0.0.1");
  ASSERT_TRUE(rx.ok()) << rx.error().message;
  auto o = options_for(server, Wire::kText);
  o.udp_lease_s = 0.3;  // renewed every 0.1 s
  Client c(o);
  ASSERT_TRUE(c.connect(2s).ok());
  v1::Subscribe s;
  s.set_format(v1::PROTOBUF);
  s.set_transport(v1::UDP);
  s.set_udp_host("127.0.0.1");
  s.set_udp_port(rx.value().local_port());
  ASSERT_TRUE(c.subscribe(s).ok());
  const auto sent = testing::random_frame(21);
  server.publish(sent);
  auto frame = rx.value().next_frame(2s);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(MessageDifferencer::Equals(*frame, sent));
  EXPECT_FALSE(c.next_frame(0s));  // nothing on the TCP connection
  ASSERT_TRUE(drive_until_subscribes(c, server, 3));
  EXPECT_GE(c.stats().renewals, 2u);
  EXPECT_TRUE(MessageDifferencer::Equals(server.log().commands.back().subscribe(), s));
}

}  // namespace
}  // namespace percept::client
