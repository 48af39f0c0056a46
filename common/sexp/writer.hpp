#pragma once
// Writer: builds s-expression text, inserting single spaces between items.
// Output is plain ASCII readable by any s-expression reader (tested with
// GNU Guile's `read`): symbols, decimal numbers, double-quoted strings with
// backslash escapes, and lists.

#include <cstdint>
#include <string>
#include <string_view>

namespace percept::sexp {

class Writer {
 public:
  Writer() : out_(&own_) {}
  // Appends to `out` (which must outlive the writer).
  explicit Writer(std::string& out) : out_(&out) {}
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  Writer& open();                         // "("
  Writer& open(std::string_view head);    // "(head"
  Writer& close();                        // ")"
  // A symbol our reader reads back as the same symbol; throws
  // std::invalid_argument otherwise (a programming error, not bad input).
  Writer& symbol(std::string_view name);
  // A symbol when `name` is a plain lower-case identifier, else a string.
  Writer& name(std::string_view name);
  Writer& string(std::string_view contents);
  Writer& integer(std::int64_t value);
  Writer& unsigned_integer(std::uint64_t value);
  // Fixed-point with exactly `decimals` digits after the point; "-0.00" is
  // written as "0.00". Throws std::invalid_argument for NaN or infinity.
  Writer& fixed(double value, int decimals);
  // An atom written exactly as given (e.g. a number token already checked).
  Writer& raw_atom(std::string_view token);

  std::size_t depth() const { return depth_; }
  const std::string& str() const { return *out_; }
  std::string take();

 private:
  void separate();

  std::string own_;
  std::string* out_;
  std::size_t depth_ = 0;
  bool at_list_start_ = true;
};

// True if `name` is a symbol our reader reads back as that symbol.
bool is_bare_symbol(std::string_view name);
// True if `name` matches [a-z_][a-z0-9_-]*: safe in every Lisp reader.
bool is_plain_identifier(std::string_view name);

}  // namespace percept::sexp
