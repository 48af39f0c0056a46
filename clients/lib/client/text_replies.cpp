#include "client/text_replies.hpp"

#include "client/commands.hpp"
#include "frame_text/frame_text.hpp"
#include "sexp/reader.hpp"

namespace percept::client {

namespace {

using sexp::Value;

ParseError bad_reply(std::string message) { return ParseError{std::string(kErrBadReply), std::move(message), 0}; }

// The integer at items[i], if there is one.
std::optional<std::int64_t> integer_at(const Value& list, std::size_t i) {
  if (i >= list.items().size() || !list.items()[i].is_number()) return std::nullopt;
  return list.items()[i].integer();
}

// Symbol or string at items[i] as text.
std::optional<std::string> text_at(const Value& list, std::size_t i) {
  if (i >= list.items().size()) return std::nullopt;
  const auto& v = list.items()[i];
  if (!v.is_symbol() && !v.is_string()) return std::nullopt;
  return v.text();
}

Result<v1::ServerMessage> read_hello(const Value& expr) {
  v1::ServerMessage out;
  auto& hello = *out.mutable_hello();
  for (std::size_t i = 1; i < expr.items().size(); ++i) {
    const auto& clause = expr.items()[i];
    const auto key = clause.head();
    if (key == "service" || key == "version") {
      const auto text = text_at(clause, 1);
      if (!text) return bad_reply("(hello (" + std::string(key) + " ...)) needs a name");
      key == "service" ? hello.set_service(*text) : hello.set_version(*text);
    } else if (key == "protocol" || key == "robot") {
      const auto n = integer_at(clause, 1);
      if (!n || *n < 0) return bad_reply("(hello (" + std::string(key) + " ...)) needs a whole number");
      if (key == "protocol") hello.set_protocol(static_cast<v1::ProtocolVersion>(*n));
      else hello.set_robot_id(static_cast<std::uint32_t>(*n));
    } else if (key == "formats") {
      for (std::size_t f = 1; f < clause.items().size(); ++f) {
        if (const auto format = format_from_name(clause.items()[f].text())) hello.add_formats(*format);
      }
    }  // newer keys are ignored
  }
  return out;
}

Result<v1::ServerMessage> read_reply(const Value& expr) {
  v1::ServerMessage out;
  const auto head = expr.head();
  if (head == "hello") return read_hello(expr);
  if (head == "ok") {
    const auto command = text_at(expr, 1);
    if (!command) return bad_reply("(ok <command>) needs the command's name");
    out.mutable_ack()->set_command(*command);
  } else if (head == "pong") {
    const auto nonce = integer_at(expr, 1), t_client = integer_at(expr, 2), t_server = integer_at(expr, 3);
    if (!nonce || !t_client || !t_server) return bad_reply("(pong <nonce> <t_client_us> <t_server_us>) needs 3 integers");
    out.mutable_pong()->set_nonce(static_cast<std::uint64_t>(*nonce));
    out.mutable_pong()->set_t_client_us(*t_client);
    out.mutable_pong()->set_t_server_us(*t_server);
  } else if (head == "error") {
    const auto code = text_at(expr, 1);
    if (!code) return bad_reply("(error <code> \"<message>\") needs a code");
    out.mutable_error()->set_code(*code);
    out.mutable_error()->set_message(text_at(expr, 2).value_or(""));
  } else {
    return bad_reply("not a reply perceptd sends: (" + std::string(head) + " ...)");
  }
  return out;
}

}  // namespace

Result<v1::ServerMessage> read_text_message(std::string_view line) {
  const auto start = line.find_first_not_of(" \t");
  if (start != std::string_view::npos && line.substr(start).starts_with("(frame")) {
    auto frame = frame_text::read(line);
    if (!frame) return frame.error();
    v1::ServerMessage out;
    *out.mutable_frame() = std::move(frame).value();
    return out;
  }
  auto expr = sexp::read_one(line, frame_text::frame_limits());
  if (!expr) return expr.error();
  return read_reply(expr.value());
}

}  // namespace percept::client
