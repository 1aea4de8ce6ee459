// Tests of io/text_wrap.hpp: paragraphs break at spaces into lines of at most the width, with the
// first and the following indents; a word longer than a line stays whole; UTF-8 characters count
// as one column each.
#include "hexapod/io/text_wrap.hpp"

#include <gtest/gtest.h>

namespace hexapod::io::text_wrap_test {
namespace {

TEST(TextWrap, BreaksAtSpacesWithinTheWidth) {
  EXPECT_EQ(wrap_text("one two three four", "  ", "    ", 12), "  one two\n    three\n    four\n");
  EXPECT_EQ(wrap_text("short", "", "  ", 12), "short\n");
  // A line of exactly the width is kept.
  EXPECT_EQ(wrap_text("abcde fghij", "", "", 11), "abcde fghij\n");
  EXPECT_EQ(wrap_text("abcde fghij", "", "", 10), "abcde\nfghij\n");
}

TEST(TextWrap, ALongWordStaysWholeOnItsOwnLine) {
  EXPECT_EQ(wrap_text("a configs/a-very-long-file-name.yaml b", "", "  ", 10),
            "a\n  configs/a-very-long-file-name.yaml\n  b\n");
}

TEST(TextWrap, AnEquationIsNotBrokenAtItsEqualsSign) {
  EXPECT_EQ(wrap_text("tolerances theta_x = theta_y = +-1 arcsec", "", "  ", 33),
            "tolerances\n  theta_x = theta_y = +-1 arcsec\n");
  EXPECT_EQ(wrap_text("at theta = 0.0 deg", "", "", 12), "at\ntheta = 0.0 deg\n");
}

TEST(TextWrap, ANumberStaysWithTheWordBeforeItAndWithItsUnit) {
  EXPECT_EQ(wrapped("offset errors 1 mm, gain errors 0", "  ", 16),
            "  offset\n  errors 1 mm,\n  gain errors 0\n");
  EXPECT_EQ(wrapped("   ", "  "), "");
}

TEST(TextWrap, RunsOfSpacesCollapseAndNothingIsLost) {
  EXPECT_EQ(wrap_text("  a   b  ", "", "", 100), "a b\n");
  EXPECT_EQ(wrap_text("", "  ", "  ", 100), "  \n");
}

TEST(TextWrap, CountsUtf8CharactersAsColumns) {
  EXPECT_EQ(text_columns("θ = 30°"), 7);
  // Seven columns fit a width of 8 with a one-column word after a space? 7 + 1 + 1 = 9: no.
  EXPECT_EQ(wrap_text("θ = 30° x", "", "", 8), "θ = 30°\nx\n");
  EXPECT_EQ(wrap_text("θ = 30° x", "", "", 9), "θ = 30° x\n");
}

}  // namespace
}  // namespace hexapod::io::text_wrap_test
