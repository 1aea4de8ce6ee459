// Tests of io/markdown_width.hpp: a long paragraph or list item is wrapped without starting a
// line that would open another block; a wide table is split into tables of its key columns and
// the others shared out evenly; code, headings and what fits are unchanged.
#include "hexapod/io/markdown_width.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hexapod::io::markdown_width_test {
namespace {

TEST(MarkdownWidth, WhatFitsIsUnchanged) {
  const std::string md =
      "# A heading that is longer than the width\n\nshort\n\n```\na code line too wide\n```\n"
      "| a | b |\n|---|---|\n| 1 | 2 |\n";
  EXPECT_EQ(fit_markdown(md, 16), md);
}

TEST(MarkdownWidth, ParagraphsAndItemsWrapWithoutOpeningABlock) {
  EXPECT_EQ(fit_markdown("one two three four five\n", 14), "one two three\nfour five\n");
  EXPECT_EQ(fit_markdown("- one two three four five\n", 14), "- one two\n  three four\n  five\n");
  // "- 3" or "1." at the start of a line would open a list: the break comes a word earlier.
  EXPECT_EQ(fit_markdown("aaaa bbbb cccc - dd\n", 14), "aaaa bbbb\ncccc - dd\n");
  EXPECT_EQ(fit_markdown("aaaa bbbb cccc 1. dd\n", 14), "aaaa bbbb\ncccc 1. dd\n");
}

TEST(MarkdownWidth, AWideTableIsSplitRepeatingItsKeyColumns) {
  const std::string md =
      "| k | aaaa | bbbb | cccc | dddd |\n|---|---:|---:|---:|---:|\n| r1 | 1 | 2 | 3 | 4 |\n";
  EXPECT_EQ(fit_markdown(md, 21),  // a column is as wide as its widest cell, "---" too
            "| k | aaaa | bbbb |\n|---|---:|---:|\n| r1 | 1 | 2 |\n\n"
            "| k | cccc | dddd |\n|---|---:|---:|\n| r1 | 3 | 4 |\n");
  EXPECT_EQ(fit_markdown(md, 24, 2),
            "| k | aaaa | bbbb |\n|---|---:|---:|\n| r1 | 1 | 2 |\n\n"
            "| k | aaaa | cccc |\n|---|---:|---:|\n| r1 | 1 | 3 |\n\n"
            "| k | aaaa | dddd |\n|---|---:|---:|\n| r1 | 1 | 4 |\n");
}

TEST(MarkdownWidth, AnEscapedPipeStaysInItsCell) {
  const std::string md = "| max \\|F/w\\| | aaaaaaaa | bbbbbbbb |\n|---|---|---|\n| 1 | 2 | 3 |\n";
  EXPECT_EQ(fit_markdown(md, 30),
            "| max \\|F/w\\| | aaaaaaaa |\n|---|---|\n| 1 | 2 |\n\n"
            "| max \\|F/w\\| | bbbbbbbb |\n|---|---|\n| 1 | 3 |\n");
}

}  // namespace
}  // namespace hexapod::io::markdown_width_test
