#include <gtest/gtest.h>

#include <string>

#include "sexp/reader.hpp"

namespace percept::sexp {
namespace {

Value read_ok(std::string_view text, const Limits& limits = {}) {
  auto r = read_one(text, limits);
  EXPECT_TRUE(r.ok()) << text << " -> " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : Value{};
}

std::string error_code(std::string_view text, const Limits& limits = {}) {
  auto r = read_one(text, limits);
  return r.ok() ? "ok" : r.error().code;
}

TEST(SexpReader, ReadsNestedListsOfAtoms) {
  const Value v = read_ok(R"((frame 12 (see 40.125) (object_name ball) (vel 0.1 -2 +3e2) "a \"b\"\n"))");
  ASSERT_TRUE(v.is_list());
  EXPECT_EQ(v.head(), "frame");
  ASSERT_EQ(v.items().size(), 6u);
  EXPECT_EQ(v.items()[1].integer(), 12);
  const Value& see = v.items()[2];
  EXPECT_EQ(see.head(), "see");
  EXPECT_DOUBLE_EQ(see.items()[1].number(), 40.125);
  EXPECT_FALSE(see.items()[1].integer().has_value());
  EXPECT_TRUE(v.items()[3].items()[1].is_symbol("ball"));
  const auto& vel = v.items()[4].items();
  EXPECT_DOUBLE_EQ(vel[1].number(), 0.1);
  EXPECT_EQ(vel[2].integer(), -2);
  EXPECT_DOUBLE_EQ(vel[3].number(), 300.0);
  EXPECT_TRUE(v.items()[5].is_string());
  EXPECT_EQ(v.items()[5].text(), "a \"b\"\n");
}

TEST(SexpReader, TellsNumbersFromSymbols) {
  for (const char* sym : {"-", "+", "1+", "1e", ".", "e5", "1.2.3", "--1", "x1", "nan", "inf"}) {
    EXPECT_TRUE(read_ok(sym).is_symbol()) << sym;
  }
  for (const char* num : {"0", "-0", "+7", "1.", ".5", "-.5", "1e3", "1E-3", "2.5e+2"}) {
    EXPECT_TRUE(read_ok(num).is_number()) << num;
  }
}

TEST(SexpReader, SkipsCommentsAndSpace) {
  const Value v = read_ok("  ; leading comment\n(a ; inner\n b)\t\r\n; trailing");
  ASSERT_EQ(v.items().size(), 2u);
  EXPECT_TRUE(v.items()[1].is_symbol("b"));
}

TEST(SexpReader, ReadAllReturnsEveryTopLevelExpression) {
  auto r = read_all("(frame 1) (frame 2)  sym 3");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.value().size(), 4u);
  EXPECT_EQ(r.value()[1].items()[1].integer(), 2);
  auto empty = read_all("  ; nothing\n");
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty.value().empty());
}

TEST(SexpReader, AcceptsUtf8InStringsAndSymbols) {
  const Value v = read_ok("(name \"Gr\xC3\xBC\xC3\x9F" "e\" \xE2\x9A\xBD)");
  EXPECT_EQ(v.items()[1].text(), "Gr\xC3\xBC\xC3\x9F" "e");
  EXPECT_TRUE(v.items()[2].is_symbol("\xE2\x9A\xBD"));
}

TEST(SexpReaderLimits, TooLong) {
  Limits l;
  l.max_input_bytes = 10;
  EXPECT_EQ(error_code("(a b c d e)", l), kErrTooLong);  // 11 bytes
  EXPECT_EQ(error_code("(a b c d)", l), "ok");          // 9 bytes
}

TEST(SexpReaderLimits, TooDeep) {
  Limits l;
  l.max_depth = 3;
  EXPECT_EQ(error_code("(((x)))", l), "ok");
  EXPECT_EQ(error_code("((((x))))", l), kErrTooDeep);
  // Far beyond any stack: still an error, not a crash.
  const std::string deep(100000, '(');
  Limits big;
  big.max_input_bytes = 1 << 20;
  EXPECT_EQ(error_code(deep, big), kErrTooDeep);
}

TEST(SexpReaderLimits, TokenTooLong) {
  Limits l;
  l.max_token_bytes = 8;
  EXPECT_EQ(error_code("(abcdefgh)", l), "ok");
  EXPECT_EQ(error_code("(abcdefghi)", l), kErrTokenTooLong);
  EXPECT_EQ(error_code("\"abcdefghi\"", l), kErrTokenTooLong);
  EXPECT_EQ(error_code("123456789", l), kErrTokenTooLong);
}

TEST(SexpReaderLimits, TooManyNodes) {
  Limits l;
  l.max_nodes = 4;
  EXPECT_EQ(error_code("(a b c)", l), "ok");  // list + 3 atoms
  EXPECT_EQ(error_code("(a b c d)", l), kErrTooManyNodes);
}

TEST(SexpReaderErrors, Unterminated) {
  EXPECT_EQ(error_code("(frame 1 (see 2)"), kErrUnterminatedList);
  EXPECT_EQ(error_code("(a \"open string)"), kErrUnterminatedString);
  EXPECT_EQ(error_code("\"ends in backslash\\"), kErrUnterminatedString);
  auto r = read_one("(a (b c)");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().offset, 0u) << "points at the '(' never closed";
}

TEST(SexpReaderErrors, UnexpectedCloseAndTrailingData) {
  EXPECT_EQ(error_code(")"), kErrUnexpectedClose);
  EXPECT_EQ(error_code("(a))"), kErrTrailingData);
  EXPECT_EQ(error_code("(a) (b)"), kErrTrailingData);
  EXPECT_EQ(error_code("   "), kErrEmpty);
  EXPECT_EQ(read_all("(a))").error().code, kErrUnexpectedClose);
}

TEST(SexpReaderErrors, NonUtf8Bytes) {
  EXPECT_EQ(error_code("(a \xFF)"), kErrInvalidUtf8);
  EXPECT_EQ(error_code("(a \"\xC3\")"), kErrInvalidUtf8);           // truncated sequence
  EXPECT_EQ(error_code("(\xC0\xAF)"), kErrInvalidUtf8);             // overlong '/'
  EXPECT_EQ(error_code("(\xED\xA0\x80)"), kErrInvalidUtf8);         // surrogate
  EXPECT_EQ(error_code("(\xF4\x90\x80\x80)"), kErrInvalidUtf8);     // above U+10FFFF
  auto r = read_one("(abc \xFE)");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().offset, 5u);
}

TEST(SexpReaderErrors, ControlCharactersAndBadEscapes) {
  EXPECT_EQ(error_code(std::string("(a\0b)", 5)), kErrControlCharacter);
  EXPECT_EQ(error_code("(a \x07)"), kErrControlCharacter);
  EXPECT_EQ(error_code("\"bell\x07\""), kErrControlCharacter);
  EXPECT_EQ(error_code("\"\\q\""), kErrBadEscape);
}

TEST(SexpReaderErrors, HugeNumbers) {
  EXPECT_EQ(error_code("9223372036854775807"), "ok");
  EXPECT_EQ(error_code("-9223372036854775808"), "ok");
  EXPECT_EQ(error_code("9223372036854775808"), kErrNumberOutOfRange);
  EXPECT_EQ(error_code("(head 1e999 0)"), kErrNumberOutOfRange);
  EXPECT_EQ(error_code("(head -1e999 0)"), kErrNumberOutOfRange);
  EXPECT_EQ(error_code("1e-999"), kErrNumberOutOfRange);
  EXPECT_DOUBLE_EQ(read_ok("1.5e300").number(), 1.5e300);
}

TEST(SexpReaderErrors, ReplyIsAReadableErrorExpression) {
  auto r = read_one("(a \"x)");
  ASSERT_FALSE(r.ok());
  const std::string reply = error_reply(r.error());
  auto back = read_one(reply);
  ASSERT_TRUE(back.ok()) << reply;
  EXPECT_EQ(back.value().head(), "error");
  EXPECT_TRUE(back.value().items()[1].is_symbol(kErrUnterminatedString));
  EXPECT_TRUE(back.value().items()[2].is_string());
  EXPECT_NE(back.value().items()[2].text().find("never closed"), std::string::npos);
}

TEST(SexpValue, ToStringReadsBackEqual) {
  const char* text = "(frame 12 (see 40.125) (s \"q\\\"\\\\\\n\") () (x -0.50 +3))";
  const Value v = read_ok(text);
  EXPECT_EQ(to_string(v), "(frame 12 (see 40.125) (s \"q\\\"\\\\\\n\") () (x -0.50 +3))");
  EXPECT_EQ(read_ok(to_string(v)), v);
}

}  // namespace
}  // namespace percept::sexp
