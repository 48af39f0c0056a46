#include "support/fake_perceptd.hpp"

#include <deque>
#include <future>
#include <map>
#include <optional>
#include <variant>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <fcntl.h>

#include <boost/asio.hpp>

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"
#include "frame_text/names.hpp"
#include "sexp/reader.hpp"
#include "sexp/writer.hpp"
#include "time/monotonic.hpp"

namespace percept::testing {

namespace asio = boost::asio;
using boost::system::error_code;
using tcp = asio::ip::tcp;
using udp = asio::ip::udp;

namespace {

enum class Wire { kProto, kText };

v1::Error make_error(std::string code, std::string message) {
  v1::Error e;
  e.set_code(std::move(code));
  e.set_message(std::move(message));
  return e;
}

std::optional<v1::Error> read_subscribe_clause(const sexp::Value& c, v1::Subscribe& s) {
  const auto key = c.head();
  const auto& items = c.items();
  const auto arg = [&](std::size_t i) -> const sexp::Value* { return i < items.size() ? &items[i] : nullptr; };
  if (key == "format" && arg(1)) {
    const auto& f = arg(1)->text();
    s.set_format(f == "proto" ? v1::PROTOBUF : f == "literal" ? v1::SEXP_LITERAL : v1::SEXP);
  } else if (key == "kinds") {
    for (std::size_t i = 1; i < items.size(); ++i) s.add_kinds(frame_text::kind_from_name(items[i].text()));
  } else if ((key == "free_space" || key == "paper") && arg(1)) {
    (key == "paper" ? s.set_paper_keys_only(arg(1)->is_symbol("on")) : s.set_free_space(arg(1)->is_symbol("on")));
  } else if (key == "rate" && arg(1) && arg(1)->is_number()) {
    s.set_max_rate_hz(static_cast<float>(arg(1)->number()));
  } else if (key == "udp" && arg(2) && arg(2)->integer()) {
    s.set_transport(v1::UDP);
    s.set_udp_host(arg(1)->text());
    s.set_udp_port(static_cast<std::uint32_t>(*arg(2)->integer()));
  } else {
    return make_error("bad_argument", "bad clause (" + std::string(key) + " ...)");
  }
  return std::nullopt;
}

// A text command as the ClientCommand it means, or the error perceptd would send.
std::variant<v1::ClientCommand, v1::Error> read_text_command(const std::string& line) {
  auto expr = sexp::read_one(line);
  if (!expr) return make_error(expr.error().code, expr.error().message);
  const auto& e = expr.value();
  const auto& items = e.items();
  v1::ClientCommand cmd;
  if (e.head() == "subscribe") {
    auto& s = *cmd.mutable_subscribe();
    for (std::size_t i = 1; i < items.size(); ++i) {
      if (auto error = read_subscribe_clause(items[i], s)) return *error;
    }
  } else if (e.head() == "unsubscribe") {
    cmd.mutable_unsubscribe();
  } else if (e.head() == "head" && items.size() >= 3 && items[1].is_number() && items[2].is_number()) {
    cmd.mutable_head()->set_pan_deg(static_cast<float>(items[1].number()));
    cmd.mutable_head()->set_tilt_deg(static_cast<float>(items[2].number()));
    if (items.size() > 3) cmd.mutable_head()->set_token(items[3].text());
  } else if (e.head() == "ping" && items.size() >= 2 && items[1].integer()) {
    cmd.mutable_ping()->set_nonce(static_cast<std::uint64_t>(*items[1].integer()));
    if (items.size() > 2 && items[2].integer()) cmd.mutable_ping()->set_t_client_us(*items[2].integer());
  } else {
    return make_error("unknown_command", "not a command: " + line);
  }
  return cmd;
}

// A reply as text.
std::string text_of(const v1::ServerMessage& m) {
  sexp::Writer w;
  if (m.has_ack()) w.open("ok").symbol(m.ack().command()).close();
  if (m.has_pong()) {
    w.open("pong").unsigned_integer(m.pong().nonce()).integer(m.pong().t_client_us()).integer(m.pong().t_server_us());
    w.close();
  }
  if (m.has_error()) w.open("error").symbol(m.error().code()).string(m.error().message()).close();
  if (m.has_hello()) {
    w.open("hello").open("service").symbol(m.hello().service()).close();
    w.open("version").string(m.hello().version()).close().open("protocol").integer(1).close();
    w.open("robot").unsigned_integer(m.hello().robot_id()).close();
    w.open("formats").symbol("proto").symbol("grouped").symbol("literal").close().close();
  }
  return w.take();
}

// The frame as `subscription` wants it on a stream (text: with "\n") or in a datagram.
std::string encode_frame(const v1::Frame& frame, const v1::Subscribe& s, Wire wire, bool datagram) {
  const bool proto = datagram ? (s.format() == v1::PROTOBUF || s.format() == v1::FORMAT_UNSPECIFIED)
                              : wire == Wire::kProto;
  if (proto) {
    v1::ServerMessage m;
    *m.mutable_frame() = frame;
    return datagram ? m.SerializeAsString() : delimited::encode(m);
  }
  frame_text::WriteOptions o;
  o.dialect = s.format() == v1::SEXP_LITERAL ? frame_text::Dialect::kLiteral : frame_text::Dialect::kGrouped;
  o.extended = !s.paper_keys_only();
  return frame_text::write(frame, o) + (datagram ? "" : "\n");
}

// Children the tests start must not inherit the fake's sockets: a listening
// socket held open by a child keeps its port from being listened on again.
void close_on_exec(int fd) { ::fcntl(fd, F_SETFD, FD_CLOEXEC); }

struct Session : std::enable_shared_from_this<Session> {
  Session(tcp::socket s, Wire w) : socket(std::move(s)), wire(w) {}
  tcp::socket socket;
  Wire wire;
  bool subscribed = true;  // the default subscription: every frame
  v1::Subscribe subscription;
  delimited::Decoder proto_in{4096};
  std::string text_in;
  std::deque<std::string> out;
  char buf[4096];
};

}  // namespace

struct FakePerceptd::Impl {
  explicit Impl(FakePerceptdOptions o) : options(std::move(o)) {}

  void listen();
  void accept(tcp::acceptor& acceptor, Wire wire);
  void start(const std::shared_ptr<Session>& s);
  void read(const std::shared_ptr<Session>& s);
  void on_bytes(const std::shared_ptr<Session>& s, std::string_view bytes);
  void send(const std::shared_ptr<Session>& s, std::string bytes);
  void write_next(const std::shared_ptr<Session>& s);
  v1::ServerMessage handle(const v1::ClientCommand& cmd, const udp::endpoint& peer, Session* s);
  void reply(const std::shared_ptr<Session>& s, const v1::ServerMessage& m);
  void drop(const std::shared_ptr<Session>& s);
  void read_udp();
  void record(const v1::ClientCommand& cmd);
  template <class F> void run(F&& f);  // runs f on the io thread and waits

  FakePerceptdOptions options;
  asio::io_context io;
  tcp::acceptor proto_acceptor{io}, text_acceptor{io};
  udp::socket udp_socket{io};
  std::uint16_t proto_port = 0, text_port = 0;
  std::map<Session*, std::shared_ptr<Session>> sessions;
  std::map<udp::endpoint, v1::Subscribe> udp_subscriptions;
  udp::endpoint udp_sender;
  char udp_buf[65536];
  std::thread thread;
  mutable std::mutex mutex;
  std::condition_variable cv;
  FakePerceptdLog log;
};

template <class F>
void FakePerceptd::Impl::run(F&& f) {
  std::promise<void> done;
  asio::post(io, [&] {
    f();
    done.set_value();
  });
  done.get_future().wait();
}

void FakePerceptd::Impl::listen() {
  const auto loopback = asio::ip::make_address("127.0.0.1");
  for (auto* a : {&proto_acceptor, &text_acceptor}) {
    auto& port = a == &proto_acceptor ? proto_port : text_port;
    a->open(tcp::v4());
    close_on_exec(a->native_handle());
    a->set_option(tcp::acceptor::reuse_address(true));
    a->bind(tcp::endpoint(loopback, port));
    a->listen();
    port = a->local_endpoint().port();
    accept(*a, a == &proto_acceptor ? Wire::kProto : Wire::kText);
  }
}

void FakePerceptd::Impl::accept(tcp::acceptor& acceptor, Wire wire) {
  acceptor.async_accept([this, &acceptor, wire](const error_code& ec, tcp::socket socket) {
    if (ec) return;  // closed
    close_on_exec(socket.native_handle());
    auto s = std::make_shared<Session>(std::move(socket), wire);
    start(s);
    accept(acceptor, wire);
  });
}

void FakePerceptd::Impl::start(const std::shared_ptr<Session>& s) {
  sessions[s.get()] = s;
  {
    std::lock_guard lock(mutex);
    ++log.accepted;
    log.open_sessions = sessions.size();
  }
  cv.notify_all();
  v1::ServerMessage hello;
  hello.mutable_hello()->set_service("perceptd");
  hello.mutable_hello()->set_version("0.1.0");
  hello.mutable_hello()->set_protocol(v1::PROTOCOL_VERSION_CURRENT);
  hello.mutable_hello()->set_robot_id(options.robot_id);
  for (auto f : {v1::PROTOBUF, v1::SEXP, v1::SEXP_LITERAL}) hello.mutable_hello()->add_formats(f);
  reply(s, hello);
  read(s);
}

void FakePerceptd::Impl::read(const std::shared_ptr<Session>& s) {
  s->socket.async_read_some(asio::buffer(s->buf), [this, s](const error_code& ec, std::size_t n) {
    if (ec) return drop(s);
    on_bytes(s, std::string_view(s->buf, n));
    if (s->socket.is_open()) read(s);
  });
}

void FakePerceptd::Impl::on_bytes(const std::shared_ptr<Session>& s, std::string_view bytes) {
  error_code ec;
  const auto remote = s->socket.remote_endpoint(ec);
  const udp::endpoint peer(remote.address(), remote.port());
  if (s->wire == Wire::kProto) {
    s->proto_in.feed(bytes);
    v1::ClientCommand cmd;
    using St = delimited::Decoder::Status;
    for (St st; (st = s->proto_in.next(cmd)) != St::kNeedMore;) {
      if (st == St::kFailed) {
        v1::ServerMessage m;
        *m.mutable_error() = make_error(s->proto_in.error().code, s->proto_in.error().message);
        reply(s, m);
        if (s->proto_in.failed()) return drop(s);
        continue;
      }
      reply(s, handle(cmd, peer, s.get()));
    }
    return;
  }
  s->text_in.append(bytes);
  for (auto nl = s->text_in.find('\n'); nl != std::string::npos; nl = s->text_in.find('\n')) {
    const std::string line = s->text_in.substr(0, nl);
    s->text_in.erase(0, nl + 1);
    auto parsed = read_text_command(line);
    v1::ServerMessage m;
    if (auto* e = std::get_if<v1::Error>(&parsed)) *m.mutable_error() = *e;
    else m = handle(std::get<v1::ClientCommand>(parsed), peer, s.get());
    reply(s, m);
  }
}

// Applies a command (to the TCP session `s`, if it came on one) and gives its reply.
v1::ServerMessage FakePerceptd::Impl::handle(const v1::ClientCommand& cmd, const udp::endpoint& peer, Session* s) {
  record(cmd);
  v1::ServerMessage m;
  if (s && cmd.has_subscribe()) {
    s->subscribed = true;
    s->subscription = cmd.subscribe();
  }
  if (s && cmd.has_unsubscribe()) s->subscribed = false;
  if (cmd.has_ping()) {
    m.mutable_pong()->set_nonce(cmd.ping().nonce());
    m.mutable_pong()->set_t_client_us(cmd.ping().t_client_us());
    m.mutable_pong()->set_t_server_us(monotonic_now_us() + options.clock_offset_us);
  } else if (cmd.has_head() && cmd.head().token() != options.head_token) {
    *m.mutable_error() = make_error("bad_token", "the head command's token is not net.head_token");
  } else if (cmd.has_subscribe() && cmd.subscribe().transport() == v1::UDP) {
    const auto& sub = cmd.subscribe();
    const auto host = sub.udp_host().empty() ? peer.address() : asio::ip::make_address(sub.udp_host());
    udp_subscriptions[udp::endpoint(host, static_cast<std::uint16_t>(sub.udp_port()))] = sub;
    m.mutable_ack()->set_command("subscribe");
  } else {
    m.mutable_ack()->set_command(cmd.has_subscribe() ? "subscribe" : cmd.has_unsubscribe() ? "unsubscribe" : "head");
  }
  return m;
}

void FakePerceptd::Impl::record(const v1::ClientCommand& cmd) {
  {
    std::lock_guard lock(mutex);
    log.commands.push_back(cmd);
  }
  cv.notify_all();
}

void FakePerceptd::Impl::reply(const std::shared_ptr<Session>& s, const v1::ServerMessage& m) {
  send(s, s->wire == Wire::kProto ? delimited::encode(m) : text_of(m) + "\n");
}

void FakePerceptd::Impl::send(const std::shared_ptr<Session>& s, std::string bytes) {
  s->out.push_back(std::move(bytes));
  if (s->out.size() == 1) write_next(s);
}

void FakePerceptd::Impl::write_next(const std::shared_ptr<Session>& s) {
  asio::async_write(s->socket, asio::buffer(s->out.front()), [this, s](const error_code& ec, std::size_t) {
    if (ec) return drop(s);
    s->out.pop_front();
    if (!s->out.empty()) write_next(s);
  });
}

void FakePerceptd::Impl::drop(const std::shared_ptr<Session>& s) {
  error_code ignored;
  s->socket.close(ignored);
  sessions.erase(s.get());
  {
    std::lock_guard lock(mutex);
    log.open_sessions = sessions.size();
  }
  cv.notify_all();
}

void FakePerceptd::Impl::read_udp() {
  udp_socket.async_receive_from(asio::buffer(udp_buf), udp_sender, [this](const error_code& ec, std::size_t n) {
    if (ec) return;
    const std::string bytes(udp_buf, n);
    v1::ClientCommand cmd;
    v1::ServerMessage m;
    std::string reply_bytes;
    if (!bytes.empty() && bytes.front() == '(') {
      auto parsed = read_text_command(bytes);
      if (auto* e = std::get_if<v1::Error>(&parsed)) *m.mutable_error() = *e;
      else m = handle(std::get<v1::ClientCommand>(parsed), udp_sender, nullptr);
      reply_bytes = text_of(m);
    } else {
      if (cmd.ParseFromString(bytes)) m = handle(cmd, udp_sender, nullptr);
      else *m.mutable_error() = make_error("bad_message", "not a ClientCommand");
      reply_bytes = m.SerializeAsString();
    }
    error_code ignored;
    udp_socket.send_to(asio::buffer(reply_bytes), udp_sender, 0, ignored);
    read_udp();
  });
}

FakePerceptd::FakePerceptd(FakePerceptdOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  auto& d = *impl_;
  d.listen();
  d.udp_socket.open(udp::v4());
  close_on_exec(d.udp_socket.native_handle());
  d.udp_socket.bind(udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  d.read_udp();
  d.thread = std::thread([&d] { d.io.run(); });
}

FakePerceptd::~FakePerceptd() {
  impl_->io.stop();
  impl_->thread.join();
}

std::uint16_t FakePerceptd::proto_port() const { return impl_->proto_port; }
std::uint16_t FakePerceptd::text_port() const { return impl_->text_port; }
std::uint16_t FakePerceptd::udp_port() const { return impl_->udp_socket.local_endpoint().port(); }

void FakePerceptd::publish(const v1::Frame& frame) {
  auto& d = *impl_;
  d.run([&] {
    for (auto& [key, s] : d.sessions) {
      const bool by_udp = s->subscription.transport() == v1::UDP;
      if (s->subscribed && !by_udp) d.send(s, encode_frame(frame, s->subscription, s->wire, false));
    }
    for (const auto& [to, subscription] : d.udp_subscriptions) {
      error_code ignored;
      d.udp_socket.send_to(asio::buffer(encode_frame(frame, subscription, Wire::kProto, true)), to, 0, ignored);
    }
  });
}

void FakePerceptd::send_text_line(const std::string& line) {
  auto& d = *impl_;
  d.run([&] {
    for (auto& [key, s] : d.sessions) {
      if (s->wire == Wire::kText) d.send(s, line + "\n");
    }
  });
}

void FakePerceptd::close_all() {
  auto& d = *impl_;
  d.run([&] {
    error_code ignored;
    d.proto_acceptor.close(ignored);
    d.text_acceptor.close(ignored);
    auto all = d.sessions;
    for (auto& [key, s] : all) d.drop(s);
  });
}

void FakePerceptd::reopen() {
  auto& d = *impl_;
  d.run([&] { d.listen(); });
}

bool FakePerceptd::wait_for(const std::function<bool(const FakePerceptdLog&)>& done, std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [&] { return done(impl_->log); });
}

FakePerceptdLog FakePerceptd::log() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->log;
}

}  // namespace percept::testing
