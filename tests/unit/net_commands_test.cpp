// Client commands: both wire formats read into the same Command; bad ones
// are errors with the code a client gets back.
#include "net/commands.hpp"

#include <gtest/gtest.h>

#include "net/head_lease.hpp"

namespace percept::net {
namespace {

Command text(std::string_view line) {
  auto r = parse_text_command(line, sexp::Limits{});
  EXPECT_TRUE(r.ok()) << line << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : Command{};
}

std::string text_error(std::string_view line) {
  auto r = parse_text_command(line, sexp::Limits{});
  return r.ok() ? "ok" : r.error().code;
}

TEST(NetCommands, ATextSubscribeAndItsProtobufFormAreTheSame) {
  const auto t = std::get<SubscribeCommand>(
      text("(subscribe (format proto) (kinds ball goal) (free_space on) (rate 10) (udp 127.0.0.1 6000))"));
  v1::ClientCommand c;
  auto* s = c.mutable_subscribe();
  s->set_format(v1::PROTOBUF);
  s->add_kinds(v1::BALL);
  s->add_kinds(v1::GOAL);
  s->set_free_space(true);
  s->set_max_rate_hz(10);
  s->set_transport(v1::UDP);
  s->set_udp_host("127.0.0.1");
  s->set_udp_port(6000);
  const auto p = from_proto(c);
  ASSERT_TRUE(p.ok());
  const auto& q = std::get<SubscribeCommand>(p.value());
  EXPECT_EQ(t.view, q.view);
  EXPECT_EQ(t.view.kinds_mask, (1u << v1::BALL) | (1u << v1::GOAL));
  EXPECT_EQ(t.max_rate_hz, q.max_rate_hz);
  EXPECT_TRUE(t.udp && q.udp);
  EXPECT_EQ(t.udp_host, q.udp_host);
  EXPECT_EQ(t.udp_port, q.udp_port);
}

TEST(NetCommands, TheOtherCommandsRead) {
  const auto h = std::get<HeadCommand>(text("(head 10.5 -3 \"secret\")"));
  EXPECT_DOUBLE_EQ(h.pan_deg, 10.5);
  EXPECT_DOUBLE_EQ(h.tilt_deg, -3);
  EXPECT_EQ(h.token, "secret");
  const auto p = std::get<PingCommand>(text("(ping 7 123456)"));
  EXPECT_EQ(p.nonce, 7u);
  EXPECT_EQ(p.t_client_us, 123456);
  EXPECT_TRUE(std::holds_alternative<UnsubscribeCommand>(text("(unsubscribe)")));
  const auto s = std::get<SubscribeCommand>(text("(subscribe (format literal) (paper on))"));
  EXPECT_EQ(s.view.format, v1::SEXP_LITERAL);
  EXPECT_TRUE(s.view.paper_keys_only);
  EXPECT_FALSE(s.udp);
  EXPECT_EQ(command_name(Command{s}), "subscribe");
  const auto f = std::get<CaptureFloorCommand>(text("(capture_floor \"secret\")"));
  EXPECT_EQ(f.token, "secret");
  EXPECT_EQ(command_name(Command{f}), "capture_floor");
  EXPECT_EQ(std::get<CaptureFloorCommand>(text("(capture_floor)")).token, "");
  v1::ClientCommand c;
  c.mutable_capture_floor()->set_token("t");
  EXPECT_EQ(std::get<CaptureFloorCommand>(from_proto(c).value()).token, "t");
}

TEST(NetCommands, BadCommandsGetTheirCodes) {
  EXPECT_EQ(text_error("(dance)"), kErrUnknownCommand);
  EXPECT_EQ(text_error("hello"), kErrUnknownCommand);
  EXPECT_EQ(text_error("(head 1)"), kErrBadArgument);
  EXPECT_EQ(text_error("(head nan 1)"), kErrBadArgument);
  EXPECT_EQ(text_error("(ping -1)"), kErrBadArgument);
  EXPECT_EQ(text_error("(subscribe (kinds ball dragon))"), kErrBadArgument);
  EXPECT_EQ(text_error("(subscribe (rate -2))"), kErrBadArgument);
  EXPECT_EQ(text_error("(subscribe (udp 127.0.0.1 70000))"), kErrBadArgument);
  EXPECT_EQ(text_error("(subscribe (format proto))"), kErrBadArgument);  // proto on the text port needs udp
  EXPECT_EQ(text_error("(subscribe (colour red))"), kErrBadArgument);
  EXPECT_EQ(text_error("(unsubscribe now)"), kErrBadArgument);
  EXPECT_EQ(text_error("(capture_floor 3)"), kErrBadArgument);
  EXPECT_EQ(text_error("(ping 1"), "unterminated_list");
  EXPECT_EQ(text_error(std::string(20, '(') + std::string(20, ')')), "too_deep");
  v1::ClientCommand empty;
  EXPECT_EQ(from_proto(empty).error().code, kErrUnknownCommand);
  v1::ClientCommand bad_kind;
  bad_kind.mutable_subscribe()->add_kinds(static_cast<v1::ObjectKind>(99));
  EXPECT_EQ(from_proto(bad_kind).error().code, kErrBadArgument);
  v1::ClientCommand text_by_tcp;
  text_by_tcp.mutable_subscribe()->set_format(v1::SEXP);
  EXPECT_EQ(from_proto(text_by_tcp).error().code, kErrBadArgument);
}

TEST(HeadLease, OneControllerUntilItsLeaseLapsesOrItLeaves) {
  HeadLease lease(1000, "");
  EXPECT_EQ(lease.request(1, "", 0), "");
  EXPECT_EQ(lease.request(2, "", 500), kErrNotController);
  EXPECT_EQ(lease.request(1, "", 900), "");  // renewed to 1900
  EXPECT_EQ(lease.request(2, "", 1800), kErrNotController);
  EXPECT_EQ(lease.request(2, "", 1900), "");  // lapsed
  EXPECT_EQ(*lease.holder(1900), 2u);
  lease.release(2);
  EXPECT_FALSE(lease.holder(1901));
  EXPECT_EQ(lease.request(3, "", 1901), "");
}

TEST(HeadLease, WithATokenEveryCommandMustCarryIt) {
  HeadLease lease(1000, "s3cret");
  EXPECT_EQ(lease.request(1, "", 0), kErrBadToken);
  EXPECT_EQ(lease.request(1, "guess", 0), kErrBadToken);
  EXPECT_EQ(lease.request(1, "s3cret", 0), "");
}

}  // namespace
}  // namespace percept::net
