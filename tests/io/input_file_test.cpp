// The bounded reader of every input file (io/input_file.hpp): regular files only, the size cap
// enforced while reading, and the text checks that the loaders apply to any text.
#include "hexapod/io/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "hexapod/io/input_error.hpp"
#include "support/input_errors.hpp"

namespace hexapod::io::input_file_test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() /
         ("hexapod-input-file-" + std::to_string(::getpid()) + "-" + name);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path path = scratch(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(InputFileTest, ReadsARegularFile) {
  const fs::path path = write("plain.yaml", "name: x\n");
  EXPECT_EQ(read_input_file(path.string(), TextFormat::kYaml), "name: x\n");
  fs::remove(path);
}

TEST(InputFileTest, AMissingFileIsNamed) {
  const std::string path = scratch("no-such-file.yaml").string();
  EXPECT_EQ(support::input_error_of([&] { read_input_file(path, TextFormat::kYaml); }),
            path + ": cannot open: No such file or directory");
}

TEST(InputFileTest, DevicesDirectoriesAndFifosAreNotRegularFiles) {
  EXPECT_EQ(support::input_error_of([] { read_input_file("/dev/zero", TextFormat::kYaml); }),
            "/dev/zero: not a regular file (a character device)");
  EXPECT_EQ(support::input_error_of([] { read_input_file("/dev/urandom", TextFormat::kCsv); }),
            "/dev/urandom: not a regular file (a character device)");
  const fs::path dir = scratch("dir");
  fs::create_directory(dir);
  EXPECT_EQ(support::input_error_of([&] { read_input_file(dir.string(), TextFormat::kYaml); }),
            dir.string() + ": not a regular file (a directory)");
  fs::remove(dir);
  // A FIFO without a writer: refused at once, not waited on.
  const fs::path fifo = scratch("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(support::input_error_of([&] { read_input_file(fifo.string(), TextFormat::kCsv); }),
            fifo.string() + ": not a regular file (a FIFO)");
  fs::remove(fifo);
}

TEST(InputFileTest, AFileThatStatReportsEmptyIsReadToItsEnd) {
  // /proc files are regular and report size 0; their text is read all the same.
  const std::string text = read_input_file("/proc/self/status", TextFormat::kYaml);
  EXPECT_NE(text.find("Name:"), std::string::npos);
}

TEST(InputFileTest, TheSizeCapIsEnforced) {
  const fs::path at_cap = write("at-cap.yaml", std::string(kMaxYamlBytes, 'a'));
  EXPECT_EQ(read_input_file(at_cap.string(), TextFormat::kYaml).size(), kMaxYamlBytes);
  fs::remove(at_cap);
  const fs::path over = write("over-cap.yaml", std::string(kMaxYamlBytes + 1, 'a'));
  EXPECT_EQ(support::input_error_of([&] { read_input_file(over.string(), TextFormat::kYaml); }),
            over.string() + ": too large: more than 1 MiB, the most a YAML input may hold");
  // The CSV cap is larger.
  EXPECT_EQ(read_input_file(over.string(), TextFormat::kCsv).size(), kMaxYamlBytes + 1);
  fs::remove(over);
  EXPECT_EQ(support::input_error_of(
                [] { input_text(std::string(kMaxCsvBytes + 1, 'a'), "t.csv", TextFormat::kCsv); }),
            "t.csv: too large: more than 64 MiB, the most a CSV input may hold");
}

TEST(InputFileTest, LineEndsBecomeLf) {
  EXPECT_EQ(input_text("a\r\nb\r\n", "t", TextFormat::kYaml), "a\nb\n");
  EXPECT_EQ(input_text("a\rb\r", "t", TextFormat::kYaml), "a\nb\n");
  EXPECT_EQ(input_text("a\r\rb\nc\r\n", "t", TextFormat::kCsv), "a\n\nb\nc\n");
  EXPECT_EQ(input_text("\xEF\xBB\xBF"
                       "a\tb\n",
                       "t", TextFormat::kCsv),
            "\xEF\xBB\xBF"
            "a\tb\n");
}

TEST(InputFileTest, BinaryDataIsNotText) {
  EXPECT_EQ(support::input_error_of(
                [] { input_text(std::string("a\nb\rc\0d", 7), "t.yaml", TextFormat::kYaml); }),
            "t.yaml:3: not a text file (it holds the control byte 0x00: binary data)");
  EXPECT_EQ(support::input_error_of([] {
              input_text(
                  "\x7F"
                  "ELF",
                  "t.csv", TextFormat::kCsv);
            }),
            "t.csv:1: not a text file (it holds the control byte 0x7F: binary data)");
}

}  // namespace
}  // namespace hexapod::io::input_file_test
