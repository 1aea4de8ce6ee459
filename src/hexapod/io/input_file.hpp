// The one reader of every file the tool is given (designs, requirement sets, problems, metrology
// CSV): a regular file only (a device, FIFO or directory is "PATH: not a regular file (a FIFO)"),
// at most max_input_bytes(format), a cap enforced while reading (a size from stat is not trusted:
// /proc files report 0, a file may grow), so memory and time stay bounded whatever the path is.
// Its text then goes through input_text, which the text loaders (and the fuzz targets through
// them) also apply to text that did not come from a file: the same cap, no control bytes (binary
// data is "not a text file"), and every line end (CRLF, or CR alone as old Mac files have it) made
// LF. docs/formats.md, "Input files". Every error is an InputError naming the file (and the line).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hexapod::io {

enum class TextFormat { kYaml, kCsv };

// A YAML input (a design, a requirement set, a problem) is a page or two; 1 MiB is far beyond any
// real one. A metrology CSV holds up to kMaxPoses rows of about 300 bytes (15 significant digits
// per value): 64 MiB holds them with room.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxCsvBytes = std::size_t{64} << 20;
std::size_t max_input_bytes(TextFormat format);

// The bytes of the regular file at `path` (named as given in messages), as they are: what a
// provenance record hashes. The text loaders check them with input_text.
std::string read_input_bytes(const std::string& path, TextFormat format);

// The text of the regular file at `path`, checked by input_text.
std::string read_input_file(const std::string& path, TextFormat format);

// `text` checked and with LF line ends; `display_name` names it in messages.
std::string input_text(std::string_view text, const std::string& display_name, TextFormat format);

}  // namespace hexapod::io
