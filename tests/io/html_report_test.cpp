// Tests of io/html_report.hpp: each Markdown construct of our reports becomes its HTML, text is
// always escaped (never taken as HTML), images are embedded as base64 data: URLs and a missing one
// is an InputError naming it, base64 follows RFC 4648, and the shipped docs/reproduction.md
// converts whole.
#include "hexapod/io/html_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "hexapod/io/input_error.hpp"

namespace hexapod::io::html_report_test {
namespace {

namespace fs = std::filesystem;

// The <body> of the document for `markdown` (images from `dir`).
std::string body(const std::string& markdown, const fs::path& dir = fs::path(".")) {
  const std::string html = markdown_to_html(markdown, "t", dir);
  const size_t begin = html.find("<body>\n"), end = html.rfind("</body>");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  return html.substr(begin + 7, end - begin - 7);
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("hexapod-html-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& contents) const {
    fs::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << contents;
  }

 private:
  fs::path path_;
};

TEST(HtmlBase64, MatchesTheVectorsOfRfc4648) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

TEST(HtmlBase64, EncodesEveryByte) {
  EXPECT_EQ(base64_encode(std::string("\x00\xff\xfe", 3)), "AP/+");
  EXPECT_EQ(base64_encode(std::string("\x00", 1)), "AA==");
  EXPECT_EQ(base64_encode(std::string("\xfb\xff", 2)), "+/8=");
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  EXPECT_EQ(base64_encode(all),  // bytes 0 to 255, as Python's base64.b64encode writes them
            "AAECAwQFBgcICQoLDA0ODxAREhMUFRYXGBkaGxwdHh8gISIjJCUmJygpKissLS4vMDEyMzQ1Njc4OTo7"
            "PD0+P0BBQkNERUZHSElKS0xNTk9QUVJTVFVWV1hZWltcXV5fYGFiY2RlZmdoaWprbG1ub3BxcnN0dXZ3"
            "eHl6e3x9fn+AgYKDhIWGh4iJiouMjY6PkJGSk5SVlpeYmZqbnJ2en6ChoqOkpaanqKmqq6ytrq+wsbKz"
            "tLW2t7i5uru8vb6/wMHCw8TFxsfIycrLzM3Oz9DR0tPU1dbX2Nna29zd3t/g4eLj5OXm5+jp6uvs7e7v"
            "8PHy8/T19vf4+fr7/P3+/w==");
}

TEST(HtmlEscape, EscapesTheFourSpecialCharacters) {
  EXPECT_EQ(html_escape("a<b>&\"c' ±θ"), "a&lt;b&gt;&amp;&quot;c' ±θ");
  EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");
}

TEST(HtmlReport, IsACompleteSelfContainedDocument) {
  const std::string html = markdown_to_html("# Report\n", "Design <A> & \"B\"", ".");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">", 0),
            0u)
      << html;
  EXPECT_TRUE(contains(html, "<title>Design &lt;A&gt; &amp; &quot;B&quot;</title>")) << html;
  EXPECT_TRUE(contains(html, "<style>\n")) << html;
  EXPECT_TRUE(contains(html, ".pass { color:")) << html;
  EXPECT_TRUE(contains(html, ".fail { color:")) << html;
  EXPECT_TRUE(contains(html, "font-family: \"DejaVu Sans Mono\"")) << html;
  EXPECT_TRUE(contains(html,
                       "Content-Security-Policy\" content=\"default-src 'none'; img-src "
                       "data:; style-src 'unsafe-inline'"))
      << html;
  EXPECT_TRUE(contains(html, "<body>\n<h1>Report</h1>\n</body>\n</html>\n")) << html;
  EXPECT_FALSE(contains(html, "<script")) << html;
  EXPECT_FALSE(contains(html, "<link")) << html;
}

TEST(HtmlReport, WritesHeadings) {
  EXPECT_EQ(body("# One\n## Two\n### Three ###\n#### Four `x`\n"),
            "<h1>One</h1>\n<h2>Two</h2>\n<h3>Three</h3>\n<h4>Four <code>x</code></h4>\n");
  EXPECT_EQ(body("#hashtag\n"), "<p>#hashtag</p>\n");
  EXPECT_EQ(body("## C# ##\n"), "<h2>C#</h2>\n");
}

TEST(HtmlReport, JoinsConsecutiveLinesIntoParagraphs) {
  EXPECT_EQ(body("one\ntwo  \n\n\nthree\r\nfour\n"), "<p>one\ntwo</p>\n<p>three\nfour</p>\n");
  EXPECT_EQ(body("text\n# Heading\nmore\n"), "<p>text</p>\n<h1>Heading</h1>\n<p>more</p>\n");
}

TEST(HtmlReport, WritesBulletLists) {
  EXPECT_EQ(body("Intro:\n- one\n- two **b**\n  continued\n\nAfter.\n"),
            "<p>Intro:</p>\n<ul>\n<li>one</li>\n<li>two <strong>b</strong>\ncontinued</li>\n"
            "</ul>\n<p>After.</p>\n");
  EXPECT_EQ(body("- a\n\n- b\n"), "<ul>\n<li>a</li>\n<li>b</li>\n</ul>\n");
  EXPECT_EQ(body("-not a list\n"), "<p>-not a list</p>\n");
}

TEST(HtmlReport, WritesPipeTablesWithAlignment) {
  const std::string html = body(
      "| axis | value | note | centred |\n"
      "|:---|---:|---|:-:|\n"
      "| x | 1.5 | `a\\|b` | c |\n"
      "| θx | −0.640 / 0.2638 | maximum \\|F/w\\| |\n"
      "\n"
      "After.\n");
  EXPECT_EQ(html,
            "<div class=\"table\">\n<table>\n<thead>\n"
            "<tr><th class=\"left\">axis</th><th class=\"right\">value</th><th>note</th>"
            "<th class=\"center\">centred</th></tr>\n</thead>\n<tbody>\n"
            "<tr><td class=\"left\">x</td><td class=\"right num\">1.5</td>"
            "<td><code>a|b</code></td><td class=\"center\">c</td></tr>\n"
            "<tr><td class=\"left\">θx</td><td class=\"right num\">−0.640 / 0.2638</td>"
            "<td>maximum |F/w|</td><td class=\"center\"></td></tr>\n"
            "</tbody>\n</table>\n</div>\n<p>After.</p>\n");
}

TEST(HtmlReport, RightAlignsNumericCellsAndMarksPassAndFail) {
  const std::string html = body(
      "|   | x | verdict |\n|---|---|---|\n| leg 1 | -2.141 | PASS |\n"
      "| leg 2 | 1e-3 | FAIL (0.3 > 0.2) |\n| leg 3 | ±5% | **FAIL** |\n"
      "| leg 4 | 12 um | PASSED, FAILS, `PASS` |\n| leg 5 | 1.980 / 1.9777 ¹ | (missing) |\n");
  EXPECT_TRUE(contains(html,
                       "<td>leg 1</td><td class=\"num\">-2.141</td>"
                       "<td><span class=\"pass\">PASS</span></td>"))
      << html;
  EXPECT_TRUE(contains(html,
                       "<td class=\"num\">1e-3</td>"
                       "<td><span class=\"fail\">FAIL</span> (0.3 &gt; 0.2)</td>"))
      << html;
  EXPECT_TRUE(contains(html,
                       "<td class=\"num\">±5%</td>"
                       "<td><strong><span class=\"fail\">FAIL</span></strong></td>"))
      << html;
  EXPECT_TRUE(contains(
      html, "<td class=\"value\">12\u00a0um</td><td>PASSED, FAILS, <code>PASS</code></td>"))
      << html;
  EXPECT_TRUE(contains(html, "<td class=\"num\">1.980 / 1.9777 ¹</td><td>(missing)</td>")) << html;
  EXPECT_TRUE(contains(html, "<th></th><th>x</th><th>verdict</th>")) << html;
  // Outside tables the words are plain.
  EXPECT_EQ(body("PASS or FAIL\n"), "<p>PASS or FAIL</p>\n");
}

TEST(HtmlReport, KeepsEveryNumberWithItsUnit) {
  const std::string html = body(
      "| required | achieved | driven by |\n|---:|---:|---|\n"
      "| <= 50.00 um | 9.76 um | step 15.37 um at x = +5.000 mm, 3 poses |\n"
      "| >= 1.000 | 17307 N | 90.0 deg |\n");
  // A value cell never wraps, and its number and unit are joined by a no-break space.
  EXPECT_TRUE(contains(html, "<td class=\"right value\">&lt;=\u00a050.00\u00a0um</td>")) << html;
  EXPECT_TRUE(contains(html, "<td class=\"right value\">9.76\u00a0um</td>")) << html;
  EXPECT_TRUE(contains(html, "<td class=\"right value\">&gt;=\u00a01.000</td>")) << html;
  EXPECT_TRUE(contains(html, "<td class=\"right value\">17307\u00a0N</td>")) << html;
  // Inside text too, but a number before a word that is no unit keeps its space.
  EXPECT_TRUE(contains(html, "<td>step 15.37\u00a0um at x = +5.000\u00a0mm, 3 poses</td>")) << html;
  EXPECT_TRUE(contains(html, "<td class=\"value\">90.0\u00a0deg</td>")) << html;
  EXPECT_TRUE(contains(markdown_to_html("x\n", "t", "."),
                       "td.value { font-variant-numeric: tabular-nums; white-space: nowrap; }"));
}

TEST(HtmlReport, MarksRowsNotEvaluated) {
  const std::string html = body(
      "| id | result |\n|---|---|\n| range.box | NOT EVALUATED |\n| load | NOT EVALUATEDX |\n");
  EXPECT_TRUE(contains(html, "<td><span class=\"not-evaluated\">NOT EVALUATED</span></td>"))
      << html;
  EXPECT_TRUE(contains(html, "<td>NOT EVALUATEDX</td>")) << html;
  EXPECT_TRUE(contains(markdown_to_html("# R\n", "t", "."), ".not-evaluated { color:"));
}

TEST(HtmlReport, EndsATableAtABlankLineOrAnotherBlock) {
  const std::string html = body("| a | b |\n|---|---|\n| 1 | 2 | 3 |\n| 4 |\n## Next\n");
  EXPECT_TRUE(contains(html,
                       "<tr><td class=\"num\">1</td><td class=\"num\">2</td></tr>\n"
                       "<tr><td class=\"num\">4</td><td></td></tr>\n</tbody>"))
      << html;
  EXPECT_TRUE(contains(html, "</div>\n<h2>Next</h2>\n")) << html;
  // A header without a matching delimiter row is text.
  EXPECT_EQ(body("| a | b |\n|---|\n"), "<p>| a | b |\n|---|</p>\n");
  // A header alone makes a table without a body.
  EXPECT_EQ(body("| a |\n|---|\n"),
            "<div class=\"table\">\n<table>\n<thead>\n<tr><th>a</th></tr>\n</thead>\n</table>\n"
            "</div>\n");
}

TEST(HtmlReport, WritesFencedCodeBlocksVerbatim) {
  EXPECT_EQ(body("```cpp\nif (a < b && c) x = \"*y*\";\n# not a heading\n\n| no | table |\n```\n"
                 "after\n"),
            "<pre><code class=\"language-cpp\">if (a &lt; b &amp;&amp; c) x = &quot;*y*&quot;;\n"
            "# not a heading\n\n| no | table |\n</code></pre>\n<p>after</p>\n");
  EXPECT_EQ(body("```\nunclosed\n"), "<pre><code>unclosed\n</code></pre>\n");
}

TEST(HtmlReport, WritesInlineMarkup) {
  EXPECT_EQ(body("Run `hexapod analyze --out x` now.\n"),
            "<p>Run <code>hexapod analyze --out x</code> now.</p>\n");
  EXPECT_EQ(body("``a ` b``\n"), "<p><code>a ` b</code></p>\n");
  EXPECT_EQ(body("**bold** and *italic* and *it **bold** it*\n"),
            "<p><strong>bold</strong> and <em>italic</em> and <em>it <strong>bold</strong> "
            "it</em></p>\n");
  EXPECT_EQ(body("2 * 3 * 4, a*, **open, `*not*`\n"),
            "<p>2 * 3 * 4, a*, **open, <code>*not*</code></p>\n");
  EXPECT_EQ(body("\\*literal\\* and \\`tick\\` and a\\\\b, h_i/S_L\n"),
            "<p>*literal* and `tick` and a\\b, h_i/S_L</p>\n");
  EXPECT_EQ(
      body("See [Figure 3: *F/w*](figures/figure-3.png) and [the note](https://x.org/a?b=1&c=2 "
           "\"Note\").\n"),
      "<p>See <a href=\"figures/figure-3.png\">Figure 3: <em>F/w</em></a> and "
      "<a href=\"https://x.org/a?b=1&amp;c=2\" title=\"Note\">the note</a>.</p>\n");
  EXPECT_EQ(body("[not a link] (x) and [x]\n"), "<p>[not a link] (x) and [x]</p>\n");
}

TEST(HtmlReport, EscapesTextEverywhere) {
  const std::string html = body(
      "# <b>Title</b> & \"more\"\n\n"
      "Text <script>alert(1)</script> &amp; <img src=x onerror=alert(1)>\n\n"
      "- <i>item</i>\n\n"
      "| <script>alert('cell')</script> |\n|---|\n| <script>alert(2)</script> |\n\n"
      "`<code>` **<u>b</u>** [<em>x</em>](a\"b)\n");
  EXPECT_FALSE(contains(html, "<script")) << html;
  EXPECT_FALSE(contains(html, "<img")) << html;
  EXPECT_FALSE(contains(html, "<b>")) << html;
  EXPECT_FALSE(contains(html, "<i>")) << html;
  EXPECT_FALSE(contains(html, "<u>")) << html;
  EXPECT_TRUE(contains(html, "<h1>&lt;b&gt;Title&lt;/b&gt; &amp; &quot;more&quot;</h1>")) << html;
  EXPECT_TRUE(contains(html,
                       "Text &lt;script&gt;alert(1)&lt;/script&gt; &amp;amp; &lt;img src=x "
                       "onerror=alert(1)&gt;"))
      << html;
  EXPECT_TRUE(contains(html, "<th>&lt;script&gt;alert('cell')&lt;/script&gt;</th>")) << html;
  EXPECT_TRUE(contains(html, "<td>&lt;script&gt;alert(2)&lt;/script&gt;</td>")) << html;
  EXPECT_TRUE(contains(html,
                       "<code>&lt;code&gt;</code> <strong>&lt;u&gt;b&lt;/u&gt;</strong> "
                       "<a href=\"a&quot;b\">&lt;em&gt;x&lt;/em&gt;</a>"))
      << html;
}

TEST(HtmlReport, DropsUnsafeLinkTargets) {
  EXPECT_EQ(body("[a](javascript:alert(1)) [b](JavaScript:x) [c](data:text/html,x) "
                 "[d](java\\\tscript:x) [e](#top) [f](mailto:a@b.c) [g](dir/a:b)\n"),
            "<p>a b c [d](java\\\tscript:x) <a href=\"#top\">e</a> <a href=\"mailto:a@b.c\">f</a> "
            "<a href=\"dir/a:b\">g</a></p>\n");
}

TEST(HtmlReport, DropsCommentLines) {
  EXPECT_EQ(body("<!-- Generated by `hexapod reproduce`; -->\n\nText\n<!-- two\nlines -->\nEnd\n"),
            "<p>Text</p>\n<p>End</p>\n");
  EXPECT_EQ(body("<!-- never closed\n"), "<p>&lt;!-- never closed</p>\n");
}

TEST(HtmlReport, PassesUnicodeThrough) {
  EXPECT_EQ(body("± 5 µm at 30°, θ² < 1″, dL₁ — ⊕\n"),
            "<p>± 5 µm at 30°, θ² &lt; 1″, dL₁ — ⊕</p>\n");
}

TEST(HtmlReport, EmbedsImagesAsFigures) {
  const TempDir dir;
  const std::string png("\x89PNG\r\n\x1a\n fake png bytes \x00\xff", 26);
  const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"2\"/>";
  dir.write("figure-3.png", png);
  dir.write("figures/figure-4.SVG", svg);
  const std::string html = body(
      "![Figure 3: *F/w* at θ = 90° & \"γ\"](figure-3.png)\n![Figure 4](figures/figure-4.SVG)\n",
      dir.path());
  EXPECT_EQ(html, "<figure>\n<img src=\"data:image/png;base64," + base64_encode(png) +
                      "\" alt=\"Figure 3: F/w at θ = 90° &amp; &quot;γ&quot;\">\n"
                      "<figcaption>Figure 3: <em>F/w</em> at θ = 90° &amp; &quot;γ&quot;"
                      "</figcaption>\n</figure>\n"
                      "<figure>\n<img src=\"data:image/svg+xml;base64," +
                      base64_encode(svg) +
                      "\" alt=\"Figure 4\">\n<figcaption>Figure 4</figcaption>\n</figure>\n");
  // Within text an image stays inline (a <figure> cannot be inside a <p>).
  const std::string inline_image = body("See ![f3](figure-3.png) here.\n", dir.path());
  EXPECT_EQ(inline_image, "<p>See <img src=\"data:image/png;base64," + base64_encode(png) +
                              "\" alt=\"f3\"> here.</p>\n");
}

TEST(HtmlReport, RefusesAMissingOrUnsupportedImage) {
  const TempDir dir;
  dir.write("empty.png", "");
  dir.write("figure.bmp", "BM");
  const auto message = [&](const std::string& markdown) -> std::string {
    try {
      markdown_to_html(markdown, "t", dir.path());
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << markdown;
    return "";
  };
  const std::string missing = message("Text.\n\n![Figure 9](figures/figure-9-missing.png)\n");
  EXPECT_TRUE(contains(missing, "\"figures/figure-9-missing.png\"")) << missing;
  EXPECT_TRUE(contains(missing, (dir.path() / "figures/figure-9-missing.png").string())) << missing;
  EXPECT_TRUE(contains(missing, "does not exist")) << missing;
  const std::string in_table = message("| a |\n|---|\n| ![x](nowhere.svg) |\n");
  EXPECT_TRUE(contains(in_table, "\"nowhere.svg\"")) << in_table;
  const std::string empty = message("![e](empty.png)\n");
  EXPECT_TRUE(contains(empty, "\"empty.png\"") && contains(empty, "empty")) << empty;
  const std::string bmp = message("![b](figure.bmp)\n");
  EXPECT_TRUE(contains(bmp, "\"figure.bmp\"") && contains(bmp, ".png, .svg")) << bmp;
}

TEST(HtmlReport, ConvertsTheReproductionDocument) {
  const std::string markdown = read(fs::path(HEXAPOD_SOURCE_DIR) / "docs/reproduction.md");
  ASSERT_FALSE(markdown.empty());
  const std::string html = markdown_to_html(markdown, "The note's numbers, reproduced",
                                            fs::path(HEXAPOD_SOURCE_DIR) / "docs");
  EXPECT_EQ(count(html, "<table>"), count(markdown, "\n|---|"));
  EXPECT_EQ(count(html, "<h2>"), count(markdown, "\n## "));
  EXPECT_EQ(count(html, "<h3>"), count(markdown, "\n### "));
  EXPECT_EQ(count(html, "<a href=\"figures/figure-"), 7);
  EXPECT_TRUE(contains(html, "<h1>The note's numbers, reproduced</h1>"));
  EXPECT_TRUE(contains(html, "<em>The math of the hexapod system</em>"));
  EXPECT_TRUE(contains(html, "<td>maximum |F/w|, configuration 1</td>")) << html;
  EXPECT_FALSE(contains(html, "&lt;!--"));
  EXPECT_FALSE(contains(html, "<tr>|")) << html;
  EXPECT_FALSE(contains(html, "**"));  // every bold closed
}

}  // namespace
}  // namespace hexapod::io::html_report_test
