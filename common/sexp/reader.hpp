#pragma once
// Bounded s-expression reader. Never throws on bad input: every problem is a
// ParseError whose code is one of the kErr* names below and whose message
// says what was wrong and where. Grammar (docs/text-protocol.md):
//
//   input   := space* (expr space*)*
//   expr    := list | string | atom
//   list    := '(' space* (expr space*)* ')'
//   string  := '"' (char | '\"' | '\\' | '\n' | '\t' | '\r')* '"'
//   atom    := number | symbol   (a run of non-delimiter characters)
//   number  := [+-]? (digits ['.' digits*] | '.' digits) ([eE] [+-]? digits)?
//   comment := ';' to end of line (skipped like space)
//
// Input must be UTF-8; control characters other than space are rejected.

#include <string_view>
#include <vector>

#include "error/result.hpp"
#include "sexp/limits.hpp"
#include "sexp/value.hpp"

namespace percept::sexp {

inline constexpr std::string_view kErrTooLong = "too_long";
inline constexpr std::string_view kErrTooDeep = "too_deep";
inline constexpr std::string_view kErrTokenTooLong = "token_too_long";
inline constexpr std::string_view kErrTooManyNodes = "too_many_nodes";
inline constexpr std::string_view kErrUnterminatedList = "unterminated_list";
inline constexpr std::string_view kErrUnterminatedString = "unterminated_string";
inline constexpr std::string_view kErrUnexpectedClose = "unexpected_close";
inline constexpr std::string_view kErrBadEscape = "bad_escape";
inline constexpr std::string_view kErrInvalidUtf8 = "invalid_utf8";
inline constexpr std::string_view kErrControlCharacter = "control_character";
inline constexpr std::string_view kErrNumberOutOfRange = "number_out_of_range";
inline constexpr std::string_view kErrEmpty = "empty";
inline constexpr std::string_view kErrTrailingData = "trailing_data";

// Exactly one expression (surrounding space and comments allowed).
Result<Value> read_one(std::string_view text, const Limits& limits = {});
// Every top-level expression in `text` (none is fine).
Result<std::vector<Value>> read_all(std::string_view text, const Limits& limits = {});

// `(error <code> "<message>")`, the reply a client gets for bad input.
std::string error_reply(const ParseError& error);

}  // namespace percept::sexp
