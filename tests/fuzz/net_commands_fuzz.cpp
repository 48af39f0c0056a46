// Fuzzes perceptd's client-command parsers of both wire formats. The first
// byte picks one: even, the rest is a text line; odd, the rest is a stream
// of length-prefixed ClientCommands as a TCP session reads them. No crash;
// every refusal has a code and a message; every accepted command holds only
// values the server can act on.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "delimited/delimited.hpp"
#include "net/commands.hpp"

namespace {

using namespace percept;

void check(const Result<net::Command>& r) {
  if (!r.ok()) {
    if (r.error().code.empty() || r.error().message.empty()) std::abort();
    return;
  }
  const net::Command& c = r.value();
  if (const auto* s = std::get_if<net::SubscribeCommand>(&c)) {
    if (!(s->max_rate_hz >= 0) || !std::isfinite(s->max_rate_hz)) std::abort();
    if (!v1::Format_IsValid(s->view.format) || s->view.format == v1::FORMAT_UNSPECIFIED) std::abort();
    if (s->view.kinds_mask & ~((2u << v1::ObjectKind_MAX) - 2u)) std::abort();  // only real kinds
  } else if (const auto* h = std::get_if<net::HeadCommand>(&c)) {
    if (!std::isfinite(h->pan_deg) || !std::isfinite(h->tilt_deg)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    check(net::parse_text_command(rest, sexp::Limits{}));
    return 0;
  }
  delimited::Decoder d(4096);  // net.max_command_bytes' default
  d.feed(rest);
  for (int i = 0; i < 64; ++i) {
    v1::ClientCommand c;
    const auto status = d.next(c);
    if (status == delimited::Decoder::Status::kNeedMore) break;
    if (status == delimited::Decoder::Status::kFailed) {
      if (d.error().code.empty()) std::abort();
      if (d.failed()) break;
      continue;
    }
    check(net::from_proto(c));
  }
  return 0;
}
