#include "sexp/reader.hpp"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

#include "sexp/token.hpp"
#include "sexp/utf8.hpp"
#include "sexp/writer.hpp"

namespace percept::sexp {
namespace {

class Parser {
 public:
  Parser(std::string_view text, const Limits& limits) : text_(text), limits_(limits) {}

  std::optional<ParseError> check_input() const {
    if (text_.size() > limits_.max_input_bytes) {
      return fail_at(kErrTooLong, limits_.max_input_bytes,
                     "input is " + std::to_string(text_.size()) + " bytes, more than the limit of " +
                         std::to_string(limits_.max_input_bytes));
    }
    if (auto bad = first_invalid_utf8(text_)) {
      return fail_at(kErrInvalidUtf8, *bad, "byte " + std::to_string(*bad) + " is not valid UTF-8");
    }
    return std::nullopt;
  }

  // Skips space and comments; false at end of input.
  bool skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_space(c)) {
        ++pos_;
      } else if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        return true;
      }
    }
    return false;
  }

  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t pos() const { return pos_; }

  std::optional<Value> expr(std::size_t depth) {
    if (++nodes_ > limits_.max_nodes) {
      fail(kErrTooManyNodes, "more than " + std::to_string(limits_.max_nodes) + " atoms and lists");
      return std::nullopt;
    }
    const char c = text_[pos_];
    if (c == '(') return list(depth + 1);
    if (c == ')') {
      fail(kErrUnexpectedClose, "')' without a matching '('");
      return std::nullopt;
    }
    if (c == '"') return string();
    return atom();
  }

  ParseError take_error() { return std::move(*error_); }
  void fail(std::string_view code, std::string message) {
    error_ = fail_at(code, pos_, std::move(message));
  }

 private:
  static ParseError fail_at(std::string_view code, std::size_t at, std::string message) {
    return ParseError{std::string(code), std::move(message) + " (at byte " + std::to_string(at) + ")",
                      at};
  }

  std::optional<Value> list(std::size_t depth) {
    if (depth > limits_.max_depth) {
      fail(kErrTooDeep, "lists nested deeper than " + std::to_string(limits_.max_depth));
      return std::nullopt;
    }
    const std::size_t open_at = pos_;
    ++pos_;  // '('
    std::vector<Value> items;
    while (true) {
      if (!skip_space()) {
        error_ = fail_at(kErrUnterminatedList, open_at, "'(' is never closed");
        return std::nullopt;
      }
      if (text_[pos_] == ')') {
        ++pos_;
        return Value::list(std::move(items));
      }
      auto item = expr(depth);
      if (!item) return std::nullopt;
      items.push_back(std::move(*item));
    }
  }

  std::optional<Value> string() {
    const std::size_t open_at = pos_;
    ++pos_;  // '"'
    std::string out;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return Value::string(std::move(out));
      }
      if (c == '\\') {
        if (pos_ + 1 >= text_.size()) break;
        const char e = text_[pos_ + 1];
        switch (e) {
          case '"': c = '"'; break;
          case '\\': c = '\\'; break;
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          default:
            fail(kErrBadEscape, e >= 0x20 && e < 0x7f
                                    ? std::string("unknown escape '\\") + e + "' in string"
                                    : std::string("unknown escape in string"));
            return std::nullopt;
        }
        pos_ += 2;
      } else {
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
          fail(kErrControlCharacter, "control character in string");
          return std::nullopt;
        }
        ++pos_;
      }
      out.push_back(c);
      if (out.size() > limits_.max_token_bytes) {
        error_ = fail_at(kErrTokenTooLong, open_at,
                         "string longer than " + std::to_string(limits_.max_token_bytes) + " bytes");
        return std::nullopt;
      }
    }
    error_ = fail_at(kErrUnterminatedString, open_at, "string is never closed");
    return std::nullopt;
  }

  std::optional<Value> atom() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_delimiter(text_[pos_])) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c < 0x20 || c == 0x7f) {
        fail(kErrControlCharacter, "control character " + std::to_string(c) + " outside a string");
        return std::nullopt;
      }
      ++pos_;
    }
    const std::string_view token = text_.substr(start, pos_ - start);
    if (token.size() > limits_.max_token_bytes) {
      error_ = fail_at(kErrTokenTooLong, start,
                       "token longer than " + std::to_string(limits_.max_token_bytes) + " bytes");
      return std::nullopt;
    }
    if (!looks_like_number(token)) return Value::symbol(std::string(token));

    std::string_view digits = token;
    if (digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects '+'
    const char* last = digits.data() + digits.size();
    if (is_integer_token(token)) {
      std::int64_t i = 0;
      if (std::from_chars(digits.data(), last, i).ec != std::errc()) {
        error_ = fail_at(kErrNumberOutOfRange, start,
                         "integer " + std::string(token) + " does not fit in 64 bits");
        return std::nullopt;
      }
    }
    double d = 0.0;
    auto [ptr, ec] = std::from_chars(digits.data(), last, d);
    if (ec != std::errc() || ptr != last) {
      error_ = fail_at(kErrNumberOutOfRange, start,
                       "number " + std::string(token) + " is out of the range of a double");
      return std::nullopt;
    }
    return Value::number(d, std::string(token));
  }

  std::string_view text_;
  const Limits& limits_;
  std::size_t pos_ = 0;
  std::size_t nodes_ = 0;
  std::optional<ParseError> error_;
};

}  // namespace

Result<std::vector<Value>> read_all(std::string_view text, const Limits& limits) {
  Parser p(text, limits);
  if (auto bad = p.check_input()) return std::move(*bad);
  std::vector<Value> out;
  while (p.skip_space()) {
    auto v = p.expr(0);
    if (!v) return p.take_error();
    out.push_back(std::move(*v));
  }
  return out;
}

Result<Value> read_one(std::string_view text, const Limits& limits) {
  Parser p(text, limits);
  if (auto bad = p.check_input()) return std::move(*bad);
  if (!p.skip_space()) {
    p.fail(kErrEmpty, "no expression");
    return p.take_error();
  }
  auto v = p.expr(0);
  if (!v) return p.take_error();
  if (p.skip_space()) {
    p.fail(kErrTrailingData, "more than one expression");
    return p.take_error();
  }
  return std::move(*v);
}

std::string error_reply(const ParseError& error) {
  Writer w;
  w.open("error").name(error.code).string(error.message).close();
  return w.take();
}

}  // namespace percept::sexp
