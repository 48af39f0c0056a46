#include "client/commands.hpp"

#include "delimited/delimited.hpp"
#include "frame_text/names.hpp"
#include "sexp/writer.hpp"

namespace percept::client {

v1::ClientCommand subscribe_command(const v1::Subscribe& subscription) {
  v1::ClientCommand command;
  *command.mutable_subscribe() = subscription;
  return command;
}

v1::ClientCommand unsubscribe_command() {
  v1::ClientCommand command;
  command.mutable_unsubscribe();
  return command;
}

v1::ClientCommand head_command(double pan_deg, double tilt_deg, std::string_view token) {
  v1::ClientCommand command;
  auto& head = *command.mutable_head();
  head.set_pan_deg(static_cast<float>(pan_deg));
  head.set_tilt_deg(static_cast<float>(tilt_deg));
  head.set_token(std::string(token));
  return command;
}

v1::ClientCommand ping_command(std::uint64_t nonce, Micros t_client_us) {
  v1::ClientCommand command;
  command.mutable_ping()->set_nonce(nonce);
  command.mutable_ping()->set_t_client_us(t_client_us);
  return command;
}

namespace {

void write_host(sexp::Writer& w, const std::string& host) {
  if (!host.empty() && sexp::is_bare_symbol(host)) {
    w.symbol(host);
  } else {
    w.string(host);  // "" (the sender's address) and anything a symbol cannot carry
  }
}

void write_subscribe(sexp::Writer& w, const v1::Subscribe& s) {
  w.open("subscribe");
  if (s.format() != v1::FORMAT_UNSPECIFIED) w.open("format").symbol(format_name(s.format())).close();
  if (s.kinds_size() > 0) {
    w.open("kinds");
    for (int k : s.kinds()) w.symbol(frame_text::kind_name(static_cast<v1::ObjectKind>(k)));
    w.close();
  }
  if (s.free_space()) w.open("free_space").symbol("on").close();
  if (s.max_rate_hz() > 0) w.open("rate").fixed(s.max_rate_hz(), 2).close();
  if (s.paper_keys_only()) w.open("paper").symbol("on").close();
  if (s.transport() == v1::UDP) {
    w.open("udp");
    write_host(w, s.udp_host());
    w.unsigned_integer(s.udp_port()).close();
  }
  w.close();
}

}  // namespace

std::string to_text(const v1::ClientCommand& command) {
  sexp::Writer w;
  switch (command.command_case()) {
    case v1::ClientCommand::kSubscribe:
      write_subscribe(w, command.subscribe());
      break;
    case v1::ClientCommand::kUnsubscribe:
      w.open("unsubscribe").close();
      break;
    case v1::ClientCommand::kHead: {
      const auto& h = command.head();
      w.open("head").fixed(h.pan_deg(), 2).fixed(h.tilt_deg(), 2);
      if (!h.token().empty()) w.string(h.token());
      w.close();
      break;
    }
    case v1::ClientCommand::kPing:
      w.open("ping").unsigned_integer(command.ping().nonce()).integer(command.ping().t_client_us()).close();
      break;
    case v1::ClientCommand::kCaptureFloor:
      w.open("capture_floor");
      if (!command.capture_floor().token().empty()) w.string(command.capture_floor().token());
      w.close();
      break;
    case v1::ClientCommand::COMMAND_NOT_SET:
      break;
  }
  return w.take();
}

std::string encode_stream(const v1::ClientCommand& command, Wire wire) {
  if (wire == Wire::kProto) return delimited::encode(command);
  return to_text(command) + "\n";
}

std::string encode_datagram(const v1::ClientCommand& command, Wire wire) {
  return wire == Wire::kProto ? command.SerializeAsString() : to_text(command);
}

std::string_view format_name(v1::Format format) {
  switch (format) {
    case v1::PROTOBUF: return "proto";
    case v1::SEXP: return "grouped";
    case v1::SEXP_LITERAL: return "literal";
    default: return "";
  }
}

std::optional<v1::Format> format_from_name(std::string_view name) {
  if (name == "proto") return v1::PROTOBUF;
  if (name == "grouped") return v1::SEXP;
  if (name == "literal") return v1::SEXP_LITERAL;
  return std::nullopt;
}

std::optional<std::vector<v1::ObjectKind>> parse_kinds(std::string_view list, std::string* bad) {
  std::vector<v1::ObjectKind> kinds;
  while (!list.empty()) {
    const auto comma = list.find(',');
    const auto name = list.substr(0, comma);
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    if (name.empty()) continue;
    const auto kind = frame_text::kind_from_name(name);
    if (kind == v1::OBJECT_KIND_UNSPECIFIED) {
      if (bad) *bad = std::string(name);
      return std::nullopt;
    }
    kinds.push_back(kind);
  }
  return kinds;
}

}  // namespace percept::client
