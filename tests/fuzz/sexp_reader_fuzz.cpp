// Fuzzes the s-expression reader: no crash on any input, and whatever it
// accepts, written back by our writer, reads back as the same value.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sexp/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  percept::sexp::Limits limits;  // the defaults a client command gets
  auto all = percept::sexp::read_all(text, limits);
  if (!all.ok()) {
    if (all.error().code.empty() || all.error().message.empty()) std::abort();
    if (all.error().offset > size) std::abort();
    return 0;
  }
  percept::sexp::Limits roomy;  // escapes may lengthen strings
  roomy.max_input_bytes = 8 * limits.max_input_bytes;
  roomy.max_token_bytes = limits.max_token_bytes;
  for (const auto& v : all.value()) {
    const std::string again = percept::sexp::to_string(v);
    auto back = percept::sexp::read_one(again, roomy);
    if (!back.ok() || !(back.value() == v)) std::abort();
  }
  return 0;
}
