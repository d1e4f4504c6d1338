// Plugin text made safe to show (base/printable_text.hpp): no forged log
// lines, no terminal escapes, no invalid UTF-8, no megabyte lines.
#include <monocle/base/printable_text.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using monocle::printable_text;

TEST(PrintableText, PlainAndValidUtf8TextIsUnchanged) {
  EXPECT_EQ(printable_text("tracked 120 points"), "tracked 120 points");
  const std::string utf8 =
      "entropie \xc3\xa9lev\xc3\xa9"
      "e \xe2\x86\x92 \xf0\x9f\x9a\x80";
  EXPECT_EQ(printable_text(utf8), utf8);
  EXPECT_EQ(printable_text("a\\nb"), "a\\nb");  // a backslash is text, not an escape
}

TEST(PrintableText, ControlCharactersAreEscapedSoNoLineCanBeForged) {
  EXPECT_EQ(printable_text("ok\n[12:00:00.000] [error] forged"),
            "ok\\n[12:00:00.000] [error] forged");
  EXPECT_EQ(printable_text("\x1b[31mred\x1b[0m"), "\\x1b[31mred\\x1b[0m");
  EXPECT_EQ(printable_text("a\rb\tc\x7f"), "a\\rb\\tc\\x7f");
}

TEST(PrintableText, BytesThatAreNotUtf8AreEscaped) {
  EXPECT_EQ(printable_text("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printable_text("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(printable_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a surrogate
  EXPECT_EQ(printable_text("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // past U+10FFFF
  EXPECT_EQ(printable_text("\xe2\x86"), "\\xe2\\x86");                    // cut short
}

TEST(PrintableText, LongTextIsCutSayingHowMuch) {
  const std::string megabyte(std::size_t{1} << 20, 'x');
  const std::string shown = printable_text(megabyte);
  EXPECT_EQ(shown.substr(0, monocle::kMaxPluginTextBytes),
            std::string(monocle::kMaxPluginTextBytes, 'x'));
  EXPECT_EQ(shown.substr(monocle::kMaxPluginTextBytes),
            "... (" + std::to_string(megabyte.size() - monocle::kMaxPluginTextBytes) +
                " more bytes cut)");
}

TEST(PrintableText, AnExceptionAcrossTheAbiSaysWhichCallAndWhat) {
  EXPECT_EQ(monocle::exception_across_abi("process", "boom\n"),
            "a C++ exception escaped process() across the C ABI: boom\\n");
}

}  // namespace
