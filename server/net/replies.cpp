#include "net/replies.hpp"

#include "delimited/delimited.hpp"
#include "percept.pb.h"
#include "sexp/reader.hpp"
#include "sexp/writer.hpp"
#include "version/version.hpp"

namespace percept::net {

namespace {

std::string framed(Wire wire, const v1::ServerMessage& m) {
  return wire == Wire::kProtoStream ? delimited::encode(m) : m.SerializeAsString();
}

std::string line(sexp::Writer& w) {
  std::string out = w.take();
  out += '\n';
  return out;
}

}  // namespace

std::string hello_reply(Wire wire, std::uint32_t robot_id) {
  if (wire != Wire::kText) {
    v1::ServerMessage m;
    auto* h = m.mutable_hello();
    h->set_service("perceptd");
    h->set_version(std::string(kVersion));
    h->set_protocol(v1::PROTOCOL_VERSION_CURRENT);
    h->set_robot_id(robot_id);
    for (const auto f : {v1::PROTOBUF, v1::SEXP, v1::SEXP_LITERAL}) h->add_formats(f);
    return framed(wire, m);
  }
  sexp::Writer w;
  w.open("hello").open("service").symbol("perceptd").close();
  w.open("version").string(kVersion).close();
  w.open("protocol").integer(v1::PROTOCOL_VERSION_CURRENT).close();
  w.open("robot").unsigned_integer(robot_id).close();
  w.open("formats").symbol("proto").symbol("grouped").symbol("literal").close();
  w.close();
  return line(w);
}

std::string ack_reply(Wire wire, std::string_view command) {
  if (wire != Wire::kText) {
    v1::ServerMessage m;
    m.mutable_ack()->set_command(std::string(command));
    return framed(wire, m);
  }
  sexp::Writer w;
  w.open("ok").symbol(command).close();
  return line(w);
}

std::string pong_reply(Wire wire, std::uint64_t nonce, std::int64_t t_client_us, Micros t_server_us) {
  if (wire != Wire::kText) {
    v1::ServerMessage m;
    m.mutable_pong()->set_nonce(nonce);
    m.mutable_pong()->set_t_client_us(t_client_us);
    m.mutable_pong()->set_t_server_us(t_server_us);
    return framed(wire, m);
  }
  sexp::Writer w;
  w.open("pong").unsigned_integer(nonce).integer(t_client_us).integer(t_server_us).close();
  return line(w);
}

std::string error_reply(Wire wire, std::string_view code, std::string_view message) {
  if (wire != Wire::kText) {
    v1::ServerMessage m;
    m.mutable_error()->set_code(std::string(code));
    m.mutable_error()->set_message(std::string(message));
    return framed(wire, m);
  }
  std::string out = sexp::error_reply(ParseError{std::string(code), std::string(message), 0});
  out += '\n';
  return out;
}

}  // namespace percept::net
