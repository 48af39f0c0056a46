// UdpReceiver on loopback: a subscription by datagram to FakePerceptd's UDP
// command port in either command form, frames of either format, lease
// renewal, and multicast.

#include <gtest/gtest.h>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <google/protobuf/util/message_differencer.h>

#include "client/udp_receiver.hpp"
#include "frame_compare.hpp"
#include "support/fake_perceptd.hpp"
#include "support/random_frame.hpp"

namespace percept::client {
namespace {

using namespace std::chrono_literals;
using google::protobuf::util::MessageDifferencer;
using testing::FakePerceptd;

UdpReceiver open_receiver() {
  auto rx = UdpReceiver::open_unicast(0, "127.0.0.1");
  if (!rx) throw std::runtime_error(rx.error().message);
  return std::move(rx).value();
}

TEST(ClientUdp, ProtobufFramesAfterADatagramSubscription) {
  FakePerceptd server;
  UdpReceiver rx = open_receiver();
  v1::Subscribe s;
  s.set_format(v1::PROTOBUF);
  s.add_kinds(v1::BALL);
  auto ack = rx.subscribe({"127.0.0.1", server.udp_port()}, s, Wire::kProto, 2s);
  ASSERT_TRUE(ack.ok()) << ack.error().message;
  EXPECT_EQ(ack.value().command(), "subscribe");
  const auto log = server.log();
  ASSERT_EQ(log.commands.size(), 1u);
  const auto& got = log.commands[0].subscribe();
  EXPECT_EQ(got.transport(), v1::UDP);
  EXPECT_EQ(got.udp_host(), "");  // perceptd takes the sender's address
  EXPECT_EQ(got.udp_port(), rx.local_port());
  EXPECT_EQ(got.kinds_size(), 1);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto sent = testing::random_frame(seed);
    server.publish(sent);
    auto frame = rx.next_frame(2s);
    ASSERT_TRUE(frame);
    EXPECT_TRUE(MessageDifferencer::Equals(*frame, sent));
  }
  EXPECT_EQ(rx.stats().frames, 3u);
  EXPECT_EQ(rx.stats().bad_datagrams, 0u);
}

TEST(ClientUdp, TextFramesAfterATextSubscription) {
  FakePerceptd server;
  UdpReceiver rx = open_receiver();
  v1::Subscribe s;
  s.set_format(v1::SEXP);
  ASSERT_TRUE(rx.subscribe({"127.0.0.1", server.udp_port()}, s, Wire::kText, 2s).ok());
  EXPECT_EQ(server.log().commands.at(0).subscribe().format(), v1::SEXP);
  testing::RandomFrameOptions small;
  small.free_space = false;
  const auto sent = testing::random_frame(5, small);
  server.publish(sent);
  auto frame = rx.next_frame(2s);
  ASSERT_TRUE(frame);
  EXPECT_EQ(testing::frame_differences(sent, *frame), "");
}

TEST(ClientUdp, TheSubscriptionIsRenewedAtAThirdOfTheLease) {
  FakePerceptd server;
  UdpReceiver rx = open_receiver();
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(rx.subscribe({"127.0.0.1", server.udp_port()}, v1::Subscribe{}, Wire::kProto, 2s, 0.3).ok());
  for (int i = 0; i < 100 && server.log().commands.size() < 4; ++i) rx.next_message(50ms);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(server.log().commands.size(), 4u);
  EXPECT_GE(rx.stats().renewals, 3u);
  EXPECT_GE(elapsed, 300ms);  // three renewals 0.1 s apart, not at once
}

TEST(ClientUdp, MulticastFramesFromTheGroup) {
  const std::string group = "239.255.80.67";
  auto opened = UdpReceiver::open_multicast(group, 0, "127.0.0.1");
  if (!opened) GTEST_SKIP() << "no multicast on loopback here: " << opened.error().message;
  UdpReceiver rx = std::move(opened).value();
  boost::asio::io_context io;
  namespace mc = boost::asio::ip::multicast;
  boost::asio::ip::udp::socket tx(io, boost::asio::ip::udp::v4());
  tx.set_option(mc::outbound_interface(boost::asio::ip::make_address_v4("127.0.0.1")));
  tx.set_option(mc::enable_loopback(true));
  const auto sent = testing::random_frame(77);
  v1::ServerMessage m;
  *m.mutable_frame() = sent;
  const std::string bytes = m.SerializeAsString();
  tx.send_to(boost::asio::buffer(bytes), {boost::asio::ip::make_address(group), rx.local_port()});
  auto frame = rx.next_frame(2s);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(MessageDifferencer::Equals(*frame, sent));
}

TEST(ClientUdp, MulticastRefusesAUnicastGroup) {
  auto opened = UdpReceiver::open_multicast("127.0.0.1", 0);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "bad_group");
}

}  // namespace
}  // namespace percept::client
