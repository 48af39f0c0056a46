#include "sexp/writer.hpp"

#include <array>
#include <cmath>
#include <charconv>
#include <stdexcept>

#include "sexp/token.hpp"

namespace percept::sexp {

void Writer::separate() {
  if (!at_list_start_) out_->push_back(' ');
  at_list_start_ = false;
}

Writer& Writer::open() {
  separate();
  out_->push_back('(');
  ++depth_;
  at_list_start_ = true;
  return *this;
}

Writer& Writer::open(std::string_view head) {
  open();
  return symbol(head);
}

Writer& Writer::close() {
  if (depth_ == 0) throw std::logic_error("sexp::Writer::close without open");
  out_->push_back(')');
  --depth_;
  at_list_start_ = false;
  return *this;
}

Writer& Writer::symbol(std::string_view name) {
  if (!is_bare_symbol(name)) {
    throw std::invalid_argument("not a bare s-expression symbol: '" + std::string(name) + "'");
  }
  return raw_atom(name);
}

Writer& Writer::name(std::string_view name) {
  return is_plain_identifier(name) ? raw_atom(name) : string(name);
}

Writer& Writer::string(std::string_view contents) {
  separate();
  out_->push_back('"');
  for (char c : contents) {
    switch (c) {
      case '"': out_->append("\\\""); break;
      case '\\': out_->append("\\\\"); break;
      case '\n': out_->append("\\n"); break;
      case '\t': out_->append("\\t"); break;
      case '\r': out_->append("\\r"); break;
      default: out_->push_back(c);
    }
  }
  out_->push_back('"');
  return *this;
}

Writer& Writer::integer(std::int64_t value) {
  std::array<char, 24> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return raw_atom(std::string_view(buf.data(), static_cast<std::size_t>(end - buf.data())));
}

Writer& Writer::unsigned_integer(std::uint64_t value) {
  std::array<char, 24> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return raw_atom(std::string_view(buf.data(), static_cast<std::size_t>(end - buf.data())));
}

Writer& Writer::fixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument("sexp::Writer::fixed: value is not finite");
  }
  // Enough for any double in fixed notation with up to 17 decimals.
  std::array<char, 340> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value,
                                 std::chars_format::fixed, decimals);
  if (ec != std::errc()) throw std::invalid_argument("sexp::Writer::fixed: value too large");
  std::string_view text(buf.data(), static_cast<std::size_t>(end - buf.data()));
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string_view::npos) {
    text.remove_prefix(1);  // no negative zero
  }
  return raw_atom(text);
}

Writer& Writer::raw_atom(std::string_view token) {
  separate();
  out_->append(token);
  return *this;
}

std::string Writer::take() {
  std::string out = std::move(*out_);
  out_->clear();
  depth_ = 0;
  at_list_start_ = true;
  return out;
}

bool is_bare_symbol(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (is_delimiter(c) || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  }
  return !looks_like_number(name);
}

bool is_plain_identifier(std::string_view name) {
  if (name.empty()) return false;
  const char first = name.front();
  if (!((first >= 'a' && first <= 'z') || first == '_')) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace percept::sexp
