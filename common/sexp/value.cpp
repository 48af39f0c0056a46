#include "sexp/value.hpp"

#include <charconv>

#include "sexp/writer.hpp"

namespace percept::sexp {

Value Value::symbol(std::string name) {
  Value v;
  v.type_ = Type::kSymbol;
  v.text_ = std::move(name);
  return v;
}

Value Value::number(double number, std::string token) {
  Value v;
  v.type_ = Type::kNumber;
  v.number_ = number;
  v.text_ = std::move(token);
  return v;
}

Value Value::string(std::string contents) {
  Value v;
  v.type_ = Type::kString;
  v.text_ = std::move(contents);
  return v;
}

Value Value::list(std::vector<Value> items) {
  Value v;
  v.type_ = Type::kList;
  v.items_ = std::move(items);
  return v;
}

std::optional<std::int64_t> Value::integer() const {
  if (type_ != Type::kNumber) return std::nullopt;
  const char* first = text_.data();
  const char* last = text_.data() + text_.size();
  if (first != last && *first == '+') ++first;  // from_chars rejects '+'
  std::int64_t out = 0;
  auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return out;
}

std::string_view Value::head() const {
  if (type_ != Type::kList || items_.empty() || !items_.front().is_symbol()) return {};
  return items_.front().text();
}

namespace {
void write_value(Writer& w, const Value& v) {
  switch (v.type()) {
    case Value::Type::kSymbol: w.symbol(v.text()); break;
    case Value::Type::kNumber: w.raw_atom(v.text()); break;
    case Value::Type::kString: w.string(v.text()); break;
    case Value::Type::kList:
      w.open();
      for (const auto& item : v.items()) write_value(w, item);
      w.close();
      break;
  }
}
}  // namespace

std::string to_string(const Value& value) {
  Writer w;
  write_value(w, value);
  return w.take();
}

}  // namespace percept::sexp
