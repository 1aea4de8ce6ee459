// Opens an HTML file in a real browser, headless Chromium, and reports what it rendered: whether
// the page loaded, its title, the body's visible text (innerText), each <img> with its alt text,
// `complete` and natural size (an image that failed to decode has naturalWidth 0), and a
// screenshot. For tests that a report page really works in a browser, not only that its text
// looks right.
//
// How: a harness page is written next to the page (so both are file: URLs of one directory, which
// --allow-file-access-from-files lets read each other). Its script loads the page into an iframe
// filling the window and, on the iframe's load event (after every image has loaded or failed),
// writes a JSON summary of the page's document into <pre id="result">. Chromium runs once, with
// --dump-dom (the harness's DOM, printed after the load) and --screenshot; the JSON is read back
// from the dumped DOM. Chromium runs under `timeout 60`, with --no-sandbox (tests may run as
// root), and a fresh --user-data-dir that is removed afterwards, as is the harness.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

namespace hexapod::support {

struct BrowserImage {
  std::string alt;
  bool complete = false;  // also true for an image that failed (it is "broken", not loading)
  int natural_width = 0, natural_height = 0;  // 0 when the image did not decode
};

struct BrowserResult {
  bool loaded = false;  // the page loaded and its document could be read
  std::string title;
  std::string text;                  // document.body.innerText
  std::vector<BrowserImage> images;  // document.images, in document order
  // A PNG of the window (1280 x 2400 px) showing the page: <page stem>.screenshot.png beside the
  // page. Empty when Chromium did not write it.
  std::filesystem::path screenshot;
  std::string error;    // why the page did not load: the harness's message, or Chromium's stderr
  std::string command;  // the Chromium command line that was run
};

namespace browser_detail {

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Every byte but the unreserved ones (and '/' when `keep_slash`) as %XX.
inline std::string percent_encode(const std::string& s, bool keep_slash) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~' || (keep_slash && c == '/'))
      out += c;
    else
      out.append("%").append(1, kHex[u >> 4]).append(1, kHex[u & 15]);
  }
  return out;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// The harness: loads `page` (a file name in the harness's directory) into a full-window iframe and
// writes the summary as JSON, every non-ASCII character and <, >, & as \uXXXX so that the
// serialized DOM holds it verbatim.
inline std::string harness_html(const std::string& page) {
  return R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>browser check</title>
<style>
html, body { margin: 0; height: 100%; overflow: hidden; }
iframe { position: fixed; left: 0; top: 0; width: 100%; height: 100%; border: 0; }
#result { display: none; }
</style></head>
<body><pre id="result">{"loaded": false, "error": "the page's load event did not come"}</pre>
<script>
const frame = document.createElement('iframe');
frame.addEventListener('load', () => {
  const out = {loaded: false};
  try {
    const doc = frame.contentDocument;
    if (!doc || !doc.body)
      throw new Error('the page cannot be read: missing, or not of the harness\'s origin');
    out.title = doc.title;
    out.text = doc.body.innerText;
    out.images = Array.from(doc.images, img => ({alt: img.alt, complete: img.complete,
        naturalWidth: img.naturalWidth, naturalHeight: img.naturalHeight}));
    out.loaded = true;
  } catch (e) {
    out.error = String(e);
  }
  document.getElementById('result').textContent = JSON.stringify(out).replace(
      /[\u007f-\uffff<>&]/g, c => '\\u' + c.charCodeAt(0).toString(16).padStart(4, '0'));
}, {once: true});
frame.src = ')" +
         percent_encode(page, false) +
         R"(';
document.body.appendChild(frame);
</script></body></html>
)";
}

// The last `n` characters of `text`.
inline std::string tail(const std::string& text, size_t n = 2000) {
  return text.size() <= n ? text : "..." + text.substr(text.size() - n);
}

}  // namespace browser_detail

// $HEXAPOD_CHROMIUM when set, else /usr/bin/chromium (Debian package `chromium`).
inline std::filesystem::path chromium_path() {
  const char* path = std::getenv("HEXAPOD_CHROMIUM");
  return path && *path ? std::filesystem::path(path) : std::filesystem::path("/usr/bin/chromium");
}

// Whether Chromium is installed and `chromium --version` succeeds (checked once).
inline bool browser_available() {
  static const bool available = [] {
    const std::filesystem::path chromium = chromium_path();
    return ::access(chromium.c_str(), X_OK) == 0 &&
           browser_detail::run("timeout 30 " + browser_detail::shell_quote(chromium.string()) +
                               " --version >/dev/null 2>&1 </dev/null") == 0;
  }();
  return available;
}

// Opens `html` in headless Chromium (see the top of this file). Does not throw: a page that does
// not load, or a Chromium that fails or times out, gives loaded == false and the reason in error.
inline BrowserResult open_in_browser(const std::filesystem::path& html) {
  namespace fs = std::filesystem;
  using browser_detail::shell_quote;
  BrowserResult result;
  std::error_code ec;
  const fs::path page = fs::absolute(html, ec).lexically_normal();
  if (!fs::is_regular_file(page, ec)) {
    result.error = page.string() + ": no such file";
    return result;
  }
  static int counter = 0;
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const fs::path work = fs::temp_directory_path() / ("hexapod-browser-" + tag);
  const fs::path harness =
      page.parent_path() / ("." + page.filename().string() + ".harness-" + tag + ".html");
  result.screenshot = page.parent_path() / (page.stem().string() + ".screenshot.png");
  fs::remove_all(work, ec);
  fs::create_directories(work / "profile", ec);
  fs::remove(result.screenshot, ec);
  std::ofstream(harness, std::ios::binary)
      << browser_detail::harness_html(page.filename().string());

  result.command = "timeout 60 " + shell_quote(chromium_path().string()) +
                   " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage"
                   " --allow-file-access-from-files --no-first-run --no-default-browser-check"
                   " --disable-extensions --hide-scrollbars --virtual-time-budget=10000"
                   " --window-size=1280,2400 --user-data-dir=" +
                   shell_quote((work / "profile").string()) +
                   " --screenshot=" + shell_quote(result.screenshot.string()) + " --dump-dom " +
                   shell_quote("file://" + browser_detail::percent_encode(harness.string(), true));
  const int status =
      browser_detail::run(result.command + " >" + shell_quote((work / "dom").string()) + " 2>" +
                          shell_quote((work / "stderr").string()) + " </dev/null");
  const std::string dom = browser_detail::read_file(work / "dom");
  const std::string stderr_text = browser_detail::read_file(work / "stderr");
  fs::remove(harness, ec);
  fs::remove_all(work, ec);
  if (fs::file_size(result.screenshot, ec) == 0 || ec) result.screenshot.clear();

  const std::string open = "<pre id=\"result\">";
  const size_t begin = dom.find(open);
  const size_t end = begin == std::string::npos ? begin : dom.find("</pre>", begin);
  if (status != 0 || end == std::string::npos) {
    result.error = "chromium " +
                   (status == 124 ? std::string("timed out after 60 s")
                                  : "exited with status " + std::to_string(status)) +
                   (end == std::string::npos ? " without the harness's result" : "") +
                   "; stderr: " + browser_detail::tail(stderr_text);
    return result;
  }
  try {
    const nlohmann::json summary =
        nlohmann::json::parse(dom.substr(begin + open.size(), end - begin - open.size()));
    result.loaded = summary.value("loaded", false);
    result.error = summary.value("error", "");
    result.title = summary.value("title", "");
    result.text = summary.value("text", "");
    for (const nlohmann::json& image : summary.value("images", nlohmann::json::array()))
      result.images.push_back({image.value("alt", ""), image.value("complete", false),
                               image.value("naturalWidth", 0), image.value("naturalHeight", 0)});
  } catch (const nlohmann::json::exception& e) {
    result.loaded = false;
    result.error = std::string("the harness's result is not JSON: ") + e.what();
  }
  return result;
}

// Whether a missing browser is a failure (HEXAPOD_REQUIRE_BROWSER=1, as .ci/run sets) rather than a
// skipped test.
inline bool browser_required() {
  const char* required = std::getenv("HEXAPOD_REQUIRE_BROWSER");
  return required && std::string(required) == "1";
}

}  // namespace hexapod::support

// In a test body: skip without a browser, or fail when one is required.
#define HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER()                                              \
  do {                                                                                      \
    if (!hexapod::support::browser_available()) {                                           \
      if (hexapod::support::browser_required())                                             \
        FAIL() << "HEXAPOD_REQUIRE_BROWSER=1 but " << hexapod::support::chromium_path()     \
               << " is missing or does not run (Debian: apt-get install chromium)";         \
      GTEST_SKIP() << "no browser: " << hexapod::support::chromium_path()                   \
                   << " is missing or does not run (Debian: apt-get install chromium; set " \
                      "HEXAPOD_REQUIRE_BROWSER=1 to make this a failure)";                  \
    }                                                                                       \
  } while (0)
