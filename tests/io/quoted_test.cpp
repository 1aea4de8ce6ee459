// Values quoted in messages, cut at kQuotedCharacters characters (io/quoted.hpp).
#include "hexapod/io/quoted.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hexapod::io::quoted_test {
namespace {

TEST(QuotedTest, AShortValueIsQuotedWhole) {
  EXPECT_EQ(quote_value("612.5 mm"), "'612.5 mm'");
  EXPECT_EQ(quote_value(""), "''");
  EXPECT_EQ(quote_value(std::string(kQuotedCharacters, 'a')),
            "'" + std::string(kQuotedCharacters, 'a') + "'");
  EXPECT_EQ(clipped("x_mm"), "x_mm");
}

TEST(QuotedTest, ALongValueIsCutWithItsLength) {
  EXPECT_EQ(quote_value(std::string(1048576, 'a')),
            "'" + std::string(kQuotedCharacters, 'a') + "\u2026' (1048576 characters)");
  EXPECT_EQ(clipped(std::string(kQuotedCharacters + 1, 'b')),
            std::string(kQuotedCharacters, 'b') + "\u2026 (61 characters)");
}

TEST(QuotedTest, CharactersAreCodePointsNeverSplit) {
  // "µ" is two bytes: 61 of them are 61 characters, cut after 60 whole ones.
  std::string micro;
  for (int i = 0; i < 61; ++i) micro += "\u00B5";
  std::string sixty;
  for (int i = 0; i < 60; ++i) sixty += "\u00B5";
  EXPECT_EQ(quote_value(micro), "'" + sixty + "\u2026' (61 characters)");
  EXPECT_EQ(quote_value(sixty), "'" + sixty + "'");
}

}  // namespace
}  // namespace hexapod::io::quoted_test
