#pragma once
// Value: one s-expression node — a symbol, a number, a string or a list.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace percept::sexp {

class Value {
 public:
  enum class Type : std::uint8_t { kSymbol, kNumber, kString, kList };

  static Value symbol(std::string name);
  // `token` is the number as written; `number` its value.
  static Value number(double number, std::string token);
  static Value string(std::string contents);
  static Value list(std::vector<Value> items = {});

  Type type() const { return type_; }
  bool is_symbol() const { return type_ == Type::kSymbol; }
  bool is_symbol(std::string_view name) const { return is_symbol() && text_ == name; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_list() const { return type_ == Type::kList; }

  // Symbol name, string contents, or the number's token.
  const std::string& text() const { return text_; }
  double number() const { return number_; }
  // The number as an integer, if its token is an integer that fits int64.
  std::optional<std::int64_t> integer() const;
  const std::vector<Value>& items() const { return items_; }
  std::vector<Value>& items() { return items_; }

  // For a list whose first item is a symbol, that symbol; else empty.
  std::string_view head() const;

  friend bool operator==(const Value&, const Value&) = default;

 private:
  Type type_ = Type::kList;
  std::string text_;
  double number_ = 0.0;
  std::vector<Value> items_;
};

// Writes any value back as text (numbers as their original token).
std::string to_string(const Value& value);

}  // namespace percept::sexp
