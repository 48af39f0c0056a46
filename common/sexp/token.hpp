#pragma once
// Lexical rules shared by the reader and the writer.

#include <string_view>

namespace percept::sexp {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Characters that end a bare token.
inline bool is_delimiter(char c) {
  return is_space(c) || c == '(' || c == ')' || c == '"' || c == ';';
}

// Decimal number: [+-]? (digits ['.' digits*] | '.' digits) ([eE] [+-]? digits)?
inline bool looks_like_number(std::string_view t) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - start;
  };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

// True if the number token has no fraction or exponent.
inline bool is_integer_token(std::string_view t) {
  return t.find_first_of(".eE") == std::string_view::npos;
}

}  // namespace percept::sexp
