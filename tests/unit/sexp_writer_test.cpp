#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sexp/reader.hpp"
#include "sexp/writer.hpp"

namespace percept::sexp {
namespace {

TEST(SexpWriter, SpacesItemsAndNestsLists) {
  Writer w;
  w.open("frame").integer(12).open("see").fixed(40.125, 3).close().open().close().close();
  EXPECT_EQ(w.take(), "(frame 12 (see 40.125) ())");
}

TEST(SexpWriter, FixedPrecisionRoundsAndHasNoNegativeZero) {
  Writer w;
  w.fixed(3.14159, 2).fixed(-0.001, 2).fixed(-0.0, 1).fixed(2.5, 0).fixed(-1.005, 1).fixed(1e6, 3);
  EXPECT_EQ(w.take(), "3.14 0.00 0.0 2 -1.0 1000000.000");
  EXPECT_THROW(w.fixed(std::numeric_limits<double>::quiet_NaN(), 2), std::invalid_argument);
  EXPECT_THROW(w.fixed(std::numeric_limits<double>::infinity(), 2), std::invalid_argument);
}

TEST(SexpWriter, IntegersAtTheirLimits) {
  Writer w;
  w.integer(std::numeric_limits<std::int64_t>::min()).unsigned_integer(std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(w.take(), "-9223372036854775808 18446744073709551615");
}

TEST(SexpWriter, StringsAreEscapedAndReadBack) {
  const std::string nasty = "quote\" backslash\\ newline\n tab\t cr\r ( ) ;";
  Writer w;
  w.string(nasty);
  auto r = read_one(w.str());
  ASSERT_TRUE(r.ok()) << w.str();
  EXPECT_EQ(r.value().text(), nasty);
}

TEST(SexpWriter, SymbolsMustReadBackAsSymbols) {
  Writer w;
  EXPECT_NO_THROW(w.symbol("object_name"));
  EXPECT_THROW(w.symbol(""), std::invalid_argument);
  EXPECT_THROW(w.symbol("two words"), std::invalid_argument);
  EXPECT_THROW(w.symbol("12"), std::invalid_argument);
  EXPECT_THROW(w.symbol("a(b"), std::invalid_argument);
}

TEST(SexpWriter, NameFallsBackToAString) {
  Writer w;
  w.name("detect").name("Odd Stage").name("9lives");
  EXPECT_EQ(w.take(), "detect \"Odd Stage\" \"9lives\"");
}

TEST(SexpWriter, CloseWithoutOpenIsAProgrammingError) {
  Writer w;
  EXPECT_THROW(w.close(), std::logic_error);
}

TEST(SexpWriter, AppendsToAnExternalBuffer) {
  std::string line = "prefix:";
  Writer w(line);
  w.open("ping").close();
  EXPECT_EQ(line, "prefix:(ping)");
}

}  // namespace
}  // namespace percept::sexp
