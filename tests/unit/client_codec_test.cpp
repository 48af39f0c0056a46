// The client library's pure parts: command text, reply and frame decoding
// on both wires, backoff, ping arithmetic, endpoints.

#include <gtest/gtest.h>

#include <google/protobuf/util/message_differencer.h>

#include "client/backoff.hpp"
#include "client/commands.hpp"
#include "client/endpoint.hpp"
#include "client/message_decoder.hpp"
#include "client/ping.hpp"
#include "client/text_replies.hpp"
#include "delimited/delimited.hpp"
#include "frame_compare.hpp"
#include "support/random_frame.hpp"

namespace percept::client {
namespace {

using google::protobuf::util::MessageDifferencer;

TEST(ClientCommands, SubscribeTextHasOnlyTheClausesGiven) {
  v1::Subscribe s;
  EXPECT_EQ(to_text(subscribe_command(s)), "(subscribe)");
  s.set_format(v1::SEXP);
  s.add_kinds(v1::BALL);
  s.add_kinds(v1::GOAL);
  s.set_free_space(true);
  s.set_max_rate_hz(10);
  s.set_paper_keys_only(true);
  EXPECT_EQ(to_text(subscribe_command(s)),
            "(subscribe (format grouped) (kinds ball goal) (free_space on) (rate 10.00) (paper on))");
}

TEST(ClientCommands, SubscribeTextForUdp) {
  v1::Subscribe s;
  s.set_format(v1::PROTOBUF);
  s.set_transport(v1::UDP);
  s.set_udp_port(6000);
  EXPECT_EQ(to_text(subscribe_command(s)), "(subscribe (format proto) (udp \"\" 6000))");
  s.set_udp_host("robot-3.local");
  EXPECT_EQ(to_text(subscribe_command(s)), "(subscribe (format proto) (udp robot-3.local 6000))");
}

TEST(ClientCommands, HeadPingUnsubscribeText) {
  EXPECT_EQ(to_text(head_command(10.5, -5, "s3cret")), "(head 10.50 -5.00 \"s3cret\")");
  EXPECT_EQ(to_text(head_command(0, 30)), "(head 0.00 30.00)");
  EXPECT_EQ(to_text(ping_command(7, 123456)), "(ping 7 123456)");
  EXPECT_EQ(to_text(unsubscribe_command()), "(unsubscribe)");
  EXPECT_EQ(encode_stream(unsubscribe_command(), Wire::kText), "(unsubscribe)\n");
}

TEST(ClientCommands, ProtoStreamIsDelimitedAndDatagramIsBare) {
  const auto cmd = ping_command(9, -4);
  EXPECT_EQ(encode_stream(cmd, Wire::kProto), delimited::encode(cmd));
  v1::ClientCommand back;
  ASSERT_TRUE(back.ParseFromString(encode_datagram(cmd, Wire::kProto)));
  EXPECT_TRUE(MessageDifferencer::Equals(back, cmd));
}

TEST(ClientCommands, KindsFromNames) {
  EXPECT_EQ(parse_kinds("ball,goal"), (std::vector<v1::ObjectKind>{v1::BALL, v1::GOAL}));
  EXPECT_EQ(parse_kinds(""), std::vector<v1::ObjectKind>{});
  std::string bad;
  EXPECT_FALSE(parse_kinds("ball,goals", &bad));
  EXPECT_EQ(bad, "goals");
}

TEST(TextReplies, HelloOkPongError) {
  auto hello = read_text_message(
      "(hello (service perceptd) (version \"0.1.0\") (protocol 1) (robot 3) (formats proto grouped literal))");
  ASSERT_TRUE(hello.ok()) << hello.error().message;
  const auto& h = hello.value().hello();
  EXPECT_EQ(h.service(), "perceptd");
  EXPECT_EQ(h.version(), "0.1.0");
  EXPECT_EQ(h.protocol(), v1::PROTOCOL_VERSION_CURRENT);
  EXPECT_EQ(h.robot_id(), 3u);
  ASSERT_EQ(h.formats_size(), 3);
  EXPECT_EQ(h.formats(2), v1::SEXP_LITERAL);

  auto ok = read_text_message("(ok subscribe)");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value().ack().command(), "subscribe");

  auto pong = read_text_message("(pong 12 1000 -5000000)");
  ASSERT_TRUE(pong.ok());
  EXPECT_EQ(pong.value().pong().nonce(), 12u);
  EXPECT_EQ(pong.value().pong().t_client_us(), 1000);
  EXPECT_EQ(pong.value().pong().t_server_us(), -5000000);

  auto error = read_text_message("(error not_controller \"another client holds the head\")");
  ASSERT_TRUE(error.ok());
  EXPECT_EQ(error.value().error().code(), "not_controller");
  EXPECT_EQ(error.value().error().message(), "another client holds the head");
}

TEST(TextReplies, BadLinesAreErrorsWithTheirCode) {
  EXPECT_EQ(read_text_message("(frobnicate 1)").error().code, kErrBadReply);
  EXPECT_EQ(read_text_message("(pong 1 2)").error().code, kErrBadReply);
  EXPECT_EQ(read_text_message("(ok subscribe").error().code, "unterminated_list");
  EXPECT_EQ(read_text_message("(frame x)").error().code, "not_a_frame");
}

// The same frames on both wires, fed `chunk` bytes at a time.
std::vector<v1::Frame> decode_all(Wire wire, const std::string& stream, std::size_t chunk) {
  MessageDecoder decoder(wire);
  std::vector<v1::Frame> frames;
  for (std::size_t at = 0; at < stream.size(); at += chunk) {
    decoder.feed(std::string_view(stream).substr(at, chunk));
    while (auto m = decoder.next()) {
      EXPECT_TRUE(m->ok()) << m->error().code << ": " << m->error().message;
      if (m->ok() && m->value().has_frame()) frames.push_back(m->value().frame());
    }
  }
  return frames;
}

TEST(MessageDecoder, BothWiresGiveTheSameFrames) {
  std::string proto, grouped, literal;
  std::vector<v1::Frame> sent;
  frame_text::WriteOptions lit;
  lit.dialect = frame_text::Dialect::kLiteral;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    sent.push_back(testing::random_frame(seed));
    v1::ServerMessage m;
    *m.mutable_frame() = sent.back();
    delimited::append(m, proto);
    grouped += frame_text::write(sent.back()) + "\r\n";
    literal += frame_text::write(sent.back(), lit) + "\n";
    if (seed == 3) grouped += "(ok subscribe)\n\n";  // a reply and an empty line between frames
  }
  const auto p = decode_all(Wire::kProto, proto, 7);
  const auto g = decode_all(Wire::kText, grouped, 7);
  const auto l = decode_all(Wire::kText, literal, 1000);
  ASSERT_EQ(p.size(), sent.size());
  ASSERT_EQ(g.size(), sent.size());
  ASSERT_EQ(l.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(MessageDifferencer::Equals(p[i], sent[i]));
    EXPECT_EQ(testing::frame_differences(sent[i], g[i]), "") << "frame " << i;
    EXPECT_EQ(testing::frame_differences(sent[i], l[i]), "") << "frame " << i;
  }
}

TEST(MessageDecoder, AnOverlongLineIsOneErrorAndTheNextLineReads) {
  MessageDecoder decoder(Wire::kText, 64);
  decoder.feed("(frame 1 " + std::string(100, ' '));
  auto first = decoder.next();
  ASSERT_TRUE(first && !first->ok());
  EXPECT_EQ(first->error().code, "too_long");
  decoder.feed(std::string(100, ' ') + ")\n(ok head)\n");
  auto second = decoder.next();
  ASSERT_TRUE(second && second->ok());
  EXPECT_EQ(second->value().ack().command(), "head");
  EXPECT_FALSE(decoder.next());
  EXPECT_FALSE(decoder.failed());
}

TEST(MessageDecoder, ACorruptLengthPrefixFailsTheStream) {
  MessageDecoder decoder(Wire::kProto);
  decoder.feed(std::string(11, '\xff'));
  auto m = decoder.next();
  ASSERT_TRUE(m && !m->ok());
  EXPECT_EQ(m->error().code, "bad_length_prefix");
  EXPECT_TRUE(decoder.failed());
}

TEST(MessageDecoder, DatagramsOfEitherForm) {
  const auto frame = testing::random_frame(42);
  v1::ServerMessage m;
  *m.mutable_frame() = frame;
  auto proto = decode_datagram(m.SerializeAsString());
  ASSERT_TRUE(proto.ok());
  EXPECT_TRUE(MessageDifferencer::Equals(proto.value().frame(), frame));
  auto text = decode_datagram(frame_text::write(frame) + "\n");
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(testing::frame_differences(frame, text.value().frame()), "");
  EXPECT_EQ(decode_datagram("\x12\x05\x08").error().code, "bad_message");
}

TEST(Backoff, DoublesFromMinToMaxAndResets) {
  Backoff b(0.1, 1.0);
  const std::vector<long> expected_ms{100, 200, 400, 800, 1000, 1000};
  for (long ms : expected_ms) EXPECT_EQ(b.next().count(), ms * 1000);
  b.reset();
  EXPECT_EQ(b.next().count(), 100000);
}

TEST(Ping, RoundTripAndOffset) {
  v1::Pong pong;
  pong.set_nonce(5);
  pong.set_t_server_us(1'000'500);
  const auto r = ping_result(pong, 1000, 1400);
  EXPECT_EQ(r.nonce, 5u);
  EXPECT_EQ(r.rtt_us, 400);
  EXPECT_EQ(r.offset_us, 1'000'500 - 1200);  // t_server - (1000 + 1400) / 2
  pong.set_t_server_us(0);
  EXPECT_EQ(ping_result(pong, 5'000'000, 5'000'010).offset_us, -5'000'005);
}

TEST(Endpoint, HostPortForms) {
  EXPECT_EQ(parse_endpoint("robot3", 5510), (Endpoint{"robot3", 5510}));
  EXPECT_EQ(parse_endpoint("robot3:6000", 5510), (Endpoint{"robot3", 6000}));
  EXPECT_EQ(parse_endpoint(":6000", 5510), (Endpoint{"localhost", 6000}));
  EXPECT_EQ(parse_endpoint("[::1]:6000", 5510), (Endpoint{"::1", 6000}));
  EXPECT_EQ(parse_endpoint("::1", 5510), (Endpoint{"::1", 5510}));
  EXPECT_FALSE(parse_endpoint("robot3:0", 5510));
  EXPECT_FALSE(parse_endpoint("robot3:70000", 5510));
  EXPECT_FALSE(parse_endpoint("robot3:x", 5510));
  EXPECT_FALSE(parse_endpoint("[::1", 5510));
  EXPECT_EQ(to_string(Endpoint{"::1", 5510}), "[::1]:5510");
}

}  // namespace
}  // namespace percept::client
