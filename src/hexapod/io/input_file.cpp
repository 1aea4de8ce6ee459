#include "hexapod/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "hexapod/io/input_error.hpp"

namespace hexapod::io {
namespace {

// The bytes read per call.
constexpr std::size_t kChunkBytes = 64 * 1024;

// "1 MiB", "64 MiB".
std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

std::string too_large(const std::string& name, TextFormat format) {
  return name + ": too large: more than " + mebibytes(max_input_bytes(format)) + ", the most a " +
         (format == TextFormat::kYaml ? "YAML" : "CSV") + " input may hold";
}

// What a file that is not a regular one is.
const char* file_type(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

// A byte that no text file of these formats holds: a control character other than tab, LF and CR.
bool binary_byte(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::size_t max_input_bytes(TextFormat format) {
  return format == TextFormat::kYaml ? kMaxYamlBytes : kMaxCsvBytes;
}

std::string read_input_bytes(const std::string& path, TextFormat format) {
  // O_NONBLOCK: opening a FIFO with no writer returns at once, so that it can be refused.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0)
    throw InputError(path + ": cannot read: " + std::strerror(errno));
  if (!S_ISREG(status.st_mode))
    throw InputError(path + ": not a regular file (" + file_type(status.st_mode) + ")");
  const std::size_t cap = max_input_bytes(format);
  if (static_cast<std::size_t>(std::max<off_t>(status.st_size, 0)) > cap)
    throw InputError(too_large(path, format));
  std::string text;
  text.reserve(static_cast<std::size_t>(status.st_size));
  char chunk[kChunkBytes];
  while (true) {
    const ssize_t got = ::read(fd.get(), chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > cap)
      throw InputError(too_large(path, format));
    text.append(chunk, static_cast<std::size_t>(got));
  }
  return text;
}

std::string read_input_file(const std::string& path, TextFormat format) {
  return input_text(read_input_bytes(path, format), path, format);
}

std::string input_text(std::string_view text, const std::string& display_name, TextFormat format) {
  if (text.size() > max_input_bytes(format)) throw InputError(too_large(display_name, format));
  std::string lf;
  lf.reserve(text.size());
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (binary_byte(c)) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", c);
      throw InputError(display_name + ":" + std::to_string(line) +
                       ": not a text file (it holds the control byte " + byte + ": binary data)");
    }
    if (c == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;  // CRLF
      lf += '\n';
      ++line;
      continue;
    }
    if (c == '\n') ++line;
    lf += static_cast<char>(c);
  }
  return lf;
}

}  // namespace hexapod::io
