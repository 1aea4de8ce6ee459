// Tests that a report page from io/html_report.hpp renders in a real browser (headless Chromium,
// tests/support/browser.hpp): its text, tables and verdicts are there and every embedded figure
// decodes at its size; a corrupted figure is caught (naturalWidth 0), so the check can fail.
// Without Chromium the tests are skipped, unless HEXAPOD_REQUIRE_BROWSER=1 makes that a failure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>

#include "hexapod/io/html_report.hpp"
#include "support/browser.hpp"

namespace hexapod::io::html_browser_test {
namespace {

namespace fs = std::filesystem;

// ---- a minimal PNG encoder: 8-bit RGB, filter 0 on every row, zlib "stored" deflate blocks ----

uint32_t crc32(std::string_view bytes) {
  uint32_t crc = 0xffffffffu;
  for (char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = crc & 1 ? (crc >> 1) ^ 0xedb88320u : crc >> 1;
  }
  return ~crc;
}

uint32_t adler32(std::string_view bytes) {
  uint32_t a = 1, b = 0;
  for (char c : bytes) {
    a = (a + static_cast<unsigned char>(c)) % 65521;
    b = (b + a) % 65521;
  }
  return b << 16 | a;
}

void put32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>(v >> shift & 0xff);
}

std::string chunk(const std::string& type, const std::string& data) {
  std::string out;
  put32(out, static_cast<uint32_t>(data.size()));
  out += type + data;
  put32(out, crc32(type + data));
  return out;
}

// A width x height PNG of a colour gradient.
std::string png(int width, int height) {
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter type 0 (none)
    for (int x = 0; x < width; ++x) {
      raw += static_cast<char>(255 * x / width);
      raw += static_cast<char>(255 * y / height);
      raw += static_cast<char>(128);
    }
  }
  std::string zlib = "\x78\x01";  // deflate, 32K window, no preset dictionary
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    zlib += static_cast<char>(at + n >= raw.size() ? 1 : 0);  // BFINAL, BTYPE 00 (stored)
    zlib += static_cast<char>(n & 0xff);
    zlib += static_cast<char>(n >> 8);
    zlib += static_cast<char>(~n & 0xff);
    zlib += static_cast<char>(~n >> 8 & 0xff);
    zlib += raw.substr(at, n);
  }
  put32(zlib, adler32(raw));
  std::string header;
  put32(header, static_cast<uint32_t>(width));
  put32(header, static_cast<uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

// The width and height in a PNG's IHDR.
std::pair<uint32_t, uint32_t> png_size(const std::string& bytes) {
  const auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes.at(at + i));
    return v;
  };
  return {be32(16), be32(20)};
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// A fresh directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("hexapod-browser-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_ / "figures");
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& contents) const {
    std::ofstream(path_ / name, std::ios::binary) << contents;
  }

 private:
  fs::path path_;
};

// Whether every image decoded: what a report check asserts.
bool all_images_decoded(const support::BrowserResult& page) {
  for (const support::BrowserImage& image : page.images)
    if (!image.complete || image.natural_width <= 0 || image.natural_height <= 0) return false;
  return !page.images.empty();
}

std::string describe(const support::BrowserResult& page) {
  std::string out = "loaded " + std::to_string(page.loaded) + ", error: " + page.error +
                    "\ncommand: " + page.command + "\nimages:";
  for (const support::BrowserImage& image : page.images)
    out += " [" + image.alt + ": complete " + std::to_string(image.complete) + ", " +
           std::to_string(image.natural_width) + " x " + std::to_string(image.natural_height) + "]";
  return out + "\ntext:\n" + page.text;
}

constexpr int kWidth1 = 48, kHeight1 = 24, kWidth2 = 30, kHeight2 = 60;

// A report with a heading, a table with PASS and FAIL (and a cell that must stay text) and two
// figures; written as report.html into `dir`.
fs::path write_report(const TempDir& dir) {
  dir.write("figure-1.png", png(kWidth1, kHeight1));
  dir.write("figures/figure-2.png", png(kWidth2, kHeight2));
  const std::string markdown =
      "# Hexapod report: configuration 2\n\n"
      "Legs ± 0.5 mm, θ = 30°, 3 µm; `hexapod analyze` and **bold**.\n\n"
      "| check | value | verdict |\n|---|---:|---|\n"
      "| stroke [mm] | 12.5 | PASS |\n| load F/w | 0.71 | FAIL |\n"
      "| <script>document.title = 'pwned'</script> | 1 | PASS |\n\n"
      "![Figure 1: forces](figure-1.png)\n\n![Figure 2: deflection](figures/figure-2.png)\n";
  const fs::path html = dir.path() / "report.html";
  std::ofstream(html, std::ios::binary) << markdown_to_html(markdown, "Hexapod report", dir.path());
  return html;
}

TEST(BrowserPng, TheTestEncoderWritesAValidHeader) {
  const std::string bytes = png(kWidth1, kHeight1);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png_size(bytes), std::make_pair(uint32_t{kWidth1}, uint32_t{kHeight1}));
  EXPECT_EQ(crc32("123456789"), 0xcbf43926u);  // the standard check values
  EXPECT_EQ(adler32("Wikipedia"), 0x11e60398u);
}

TEST(BrowserReport, ShowsTheTextTablesAndFigures) {
  HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER();
  const TempDir dir;
  const support::BrowserResult page = support::open_in_browser(write_report(dir));
  ASSERT_TRUE(page.loaded) << describe(page);
  EXPECT_EQ(page.title, "Hexapod report") << describe(page);
  EXPECT_TRUE(contains(page.text, "Hexapod report: configuration 2")) << describe(page);
  EXPECT_TRUE(contains(page.text, "Legs ± 0.5 mm, θ = 30°, 3 µm; hexapod analyze and bold."))
      << describe(page);
  EXPECT_TRUE(contains(page.text, "FAIL")) << describe(page);
  EXPECT_TRUE(contains(page.text, "PASS")) << describe(page);
  EXPECT_TRUE(contains(page.text, "<script>document.title = 'pwned'</script>")) << describe(page);
  EXPECT_TRUE(contains(page.text, "Figure 1: forces")) << describe(page);  // the figcaptions
  EXPECT_TRUE(contains(page.text, "Figure 2: deflection")) << describe(page);

  ASSERT_EQ(page.images.size(), 2u) << describe(page);
  EXPECT_TRUE(all_images_decoded(page)) << describe(page);
  EXPECT_EQ(page.images[0].alt, "Figure 1: forces");
  EXPECT_TRUE(page.images[0].complete);
  EXPECT_EQ(page.images[0].natural_width, kWidth1);
  EXPECT_EQ(page.images[0].natural_height, kHeight1);
  EXPECT_EQ(page.images[1].alt, "Figure 2: deflection");
  EXPECT_TRUE(page.images[1].complete);
  EXPECT_EQ(page.images[1].natural_width, kWidth2);
  EXPECT_EQ(page.images[1].natural_height, kHeight2);

  ASSERT_FALSE(page.screenshot.empty()) << describe(page);
  const std::string shot = read(page.screenshot);
  ASSERT_GT(shot.size(), 24u);
  EXPECT_EQ(shot.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png_size(shot), std::make_pair(uint32_t{1280}, uint32_t{2400}));
}

TEST(BrowserReport, CatchesACorruptedFigure) {
  HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER();
  const TempDir dir;
  const fs::path html = write_report(dir);
  // The second figure's payload replaced by bad base64 (a PNG signature, then not base64).
  std::string text = read(html);
  const std::string marker = "data:image/png;base64,";
  const size_t second = text.find(marker, text.find(marker) + 1);
  ASSERT_NE(second, std::string::npos);
  const size_t payload = second + marker.size();
  text.replace(payload, text.find('"', payload) - payload, "iVBORw0KGgo$$not*base64$$");
  std::ofstream(html, std::ios::binary) << text;

  const support::BrowserResult page = support::open_in_browser(html);
  ASSERT_TRUE(page.loaded) << describe(page);
  ASSERT_EQ(page.images.size(), 2u) << describe(page);
  EXPECT_FALSE(all_images_decoded(page)) << describe(page);
  EXPECT_EQ(page.images[0].natural_width, kWidth1) << describe(page);  // the intact one
  EXPECT_EQ(page.images[1].alt, "Figure 2: deflection");
  EXPECT_TRUE(page.images[1].complete) << describe(page);  // done, and broken
  EXPECT_EQ(page.images[1].natural_width, 0) << describe(page);
  EXPECT_EQ(page.images[1].natural_height, 0) << describe(page);
}

TEST(BrowserReport, ReportsAMissingPage) {
  const TempDir dir;
  const support::BrowserResult page = support::open_in_browser(dir.path() / "no-such-report.html");
  EXPECT_FALSE(page.loaded);
  EXPECT_TRUE(contains(page.error, "no-such-report.html")) << page.error;
  EXPECT_TRUE(page.images.empty());
}

}  // namespace
}  // namespace hexapod::io::html_browser_test
