#include "net/commands.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "frame_text/names.hpp"
#include "sexp/reader.hpp"

namespace percept::net {

namespace {

ParseError bad(std::string message) { return {std::string(kErrBadArgument), std::move(message), 0}; }

Result<bool> on_off(const sexp::Value& clause) {
  const auto& it = clause.items();
  if (it.size() == 2 && it[1].is_symbol("on")) return true;
  if (it.size() == 2 && it[1].is_symbol("off")) return false;
  return bad(fmt::format("({} ...) takes on or off", clause.head()));
}

std::uint32_t kind_bit(v1::ObjectKind k) { return 1u << static_cast<unsigned>(k); }

Result<bool> apply_format(const sexp::Value& c, SubscribeCommand& s) {
  const auto& it = c.items();
  if (it.size() == 2 && it[1].is_symbol("grouped")) s.view.format = v1::SEXP;
  else if (it.size() == 2 && it[1].is_symbol("literal")) s.view.format = v1::SEXP_LITERAL;
  else if (it.size() == 2 && it[1].is_symbol("proto")) s.view.format = v1::PROTOBUF;
  else return bad("(format ...) takes grouped, literal or proto");
  return true;
}

Result<bool> apply_kinds(const sexp::Value& c, SubscribeCommand& s) {
  for (std::size_t i = 1; i < c.items().size(); ++i) {
    const auto& k = c.items()[i];
    const v1::ObjectKind kind = k.is_symbol() ? frame_text::kind_from_name(k.text()) : v1::OBJECT_KIND_UNSPECIFIED;
    if (kind == v1::OBJECT_KIND_UNSPECIFIED) {
      return bad(fmt::format("unknown kind '{}' (ball, teammate, opponent, goal, obstacle)", sexp::to_string(k)));
    }
    s.view.kinds_mask |= kind_bit(kind);
  }
  return true;
}

Result<bool> apply_rate(const sexp::Value& c, SubscribeCommand& s) {
  const auto& it = c.items();
  if (it.size() != 2 || !it[1].is_number() || !(it[1].number() >= 0) || !std::isfinite(it[1].number())) {
    return bad("(rate <hz>) takes a number of frames a second, 0 or more");
  }
  s.max_rate_hz = it[1].number();
  return true;
}

Result<bool> apply_udp(const sexp::Value& c, SubscribeCommand& s) {
  const auto& it = c.items();
  const auto port = it.size() == 3 ? it[2].integer() : std::nullopt;
  if (it.size() != 3 || !(it[1].is_symbol() || it[1].is_string() || it[1].is_number()) || !port || *port < 1 ||
      *port > 65535) {
    return bad("(udp <host> <port>) takes a host and a port 1..65535");
  }
  s.udp = true;
  s.udp_host = it[1].text();
  s.udp_port = static_cast<std::uint16_t>(*port);
  return true;
}

Result<Command> parse_subscribe(const sexp::Value& v) {
  SubscribeCommand s;
  for (std::size_t i = 1; i < v.items().size(); ++i) {
    const auto& c = v.items()[i];
    const std::string_view h = c.head();
    Result<bool> r = bad(fmt::format("unknown subscribe clause '{}' (format, kinds, free_space, rate, paper, udp)",
                                     sexp::to_string(c)));
    if (h == "format") r = apply_format(c, s);
    else if (h == "kinds") r = apply_kinds(c, s);
    else if (h == "rate") r = apply_rate(c, s);
    else if (h == "udp") r = apply_udp(c, s);
    else if (h == "free_space" || h == "paper") {
      r = on_off(c);
      if (r) (h == "paper" ? s.view.paper_keys_only : s.view.free_space) = r.value();
    }
    if (!r) return r.error();
  }
  if (s.view.format == v1::PROTOBUF && !s.udp) return bad("(format proto) needs (udp <host> <port>): this is the text port");
  return Command{s};
}

Result<Command> parse_head(const sexp::Value& v) {
  const auto& it = v.items();
  const bool shape = (it.size() == 3 || (it.size() == 4 && it[3].is_string())) && it[1].is_number() && it[2].is_number();
  if (!shape || !std::isfinite(it[1].number()) || !std::isfinite(it[2].number())) {
    return bad("(head <pan_deg> <tilt_deg> [\"token\"]) takes two numbers and an optional string");
  }
  return Command{HeadCommand{it[1].number(), it[2].number(), it.size() == 4 ? it[3].text() : std::string()}};
}

Result<Command> parse_ping(const sexp::Value& v) {
  const auto& it = v.items();
  const auto nonce = it.size() >= 2 ? it[1].integer() : std::nullopt;
  const auto t = it.size() == 3 ? it[2].integer() : std::optional<std::int64_t>(0);
  if (it.size() < 2 || it.size() > 3 || !nonce || *nonce < 0 || !t) {
    return bad("(ping <nonce> [<t_client_us>]) takes a whole number 0 or more and an optional time");
  }
  return Command{PingCommand{static_cast<std::uint64_t>(*nonce), *t}};
}

}  // namespace

Result<Command> parse_text_command(std::string_view line, const sexp::Limits& limits) {
  auto parsed = sexp::read_one(line, limits);
  if (!parsed) return parsed.error();
  const sexp::Value& v = parsed.value();
  const std::string_view h = v.head();
  const bool bare = v.items().size() == 1;
  if (h == "subscribe") return parse_subscribe(v);
  if (h == "unsubscribe" && bare) return Command{UnsubscribeCommand{}};
  if (h == "unsubscribe") return bad("(unsubscribe) takes no arguments");
  if (h == "head") return parse_head(v);
  if (h == "ping") return parse_ping(v);
  if (h == "capture_floor") {
    const auto& it = v.items();
    if (it.size() == 1 || (it.size() == 2 && it[1].is_string())) {
      return Command{CaptureFloorCommand{it.size() == 2 ? it[1].text() : std::string()}};
    }
    return bad("(capture_floor [\"token\"]) takes an optional string");
  }
  return ParseError{std::string(kErrUnknownCommand),
                    "not a command: expected (subscribe ...), (unsubscribe), (head <pan> <tilt>), (ping <n>) or "
                    "(capture_floor)", 0};
}

Result<Command> from_proto(const v1::ClientCommand& c) {
  switch (c.command_case()) {
    case v1::ClientCommand::kSubscribe: {
      const auto& p = c.subscribe();
      SubscribeCommand s;
      s.view.format = p.format() == v1::FORMAT_UNSPECIFIED ? v1::PROTOBUF : p.format();
      if (!v1::Format_IsValid(s.view.format)) return bad("unknown format");
      for (const int k : p.kinds()) {
        if (k <= 0 || k > v1::ObjectKind_MAX) return bad(fmt::format("unknown object kind {}", k));
        s.view.kinds_mask |= kind_bit(static_cast<v1::ObjectKind>(k));
      }
      s.view.free_space = p.free_space();
      s.view.paper_keys_only = p.paper_keys_only();
      if (!(p.max_rate_hz() >= 0) || !std::isfinite(p.max_rate_hz())) return bad("max_rate_hz must be 0 or more");
      s.max_rate_hz = p.max_rate_hz();
      s.udp = p.transport() == v1::UDP;
      if (s.udp && p.udp_port() > 65535) return bad("udp_port must be 1..65535");
      s.udp_host = p.udp_host();
      s.udp_port = static_cast<std::uint16_t>(p.udp_port());
      if (!s.udp && s.view.format != v1::PROTOBUF) return bad("text formats go by UDP only on this port");
      return Command{s};
    }
    case v1::ClientCommand::kUnsubscribe: return Command{UnsubscribeCommand{}};
    case v1::ClientCommand::kHead:
      if (!std::isfinite(c.head().pan_deg()) || !std::isfinite(c.head().tilt_deg())) return bad("head angles must be finite");
      return Command{HeadCommand{c.head().pan_deg(), c.head().tilt_deg(), c.head().token()}};
    case v1::ClientCommand::kPing: return Command{PingCommand{c.ping().nonce(), c.ping().t_client_us()}};
    case v1::ClientCommand::kCaptureFloor: return Command{CaptureFloorCommand{c.capture_floor().token()}};
    case v1::ClientCommand::COMMAND_NOT_SET: break;
  }
  return ParseError{std::string(kErrUnknownCommand), "a ClientCommand with no command set", 0};
}

std::string_view command_name(const Command& c) {
  switch (c.index()) {
    case 0: return "subscribe";
    case 1: return "unsubscribe";
    case 2: return "head";
    case 3: return "ping";
    default: return "capture_floor";
  }
}

}  // namespace percept::net
