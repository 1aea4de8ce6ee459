// Writing a results directory all at once: files go to a temporary sibling directory that is
// renamed to the target only when every file is written, so a failure leaves no partial output.
// Missing parent directories are made (results/ for results/<name>), and removed again when
// nothing is committed. An existing target is refused unless `force` is set (then it is
// replaced): "DIR exists: pass --force to replace it, or --out NEWDIR".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexapod::io {

class OutputDirectory {
 public:
  // Throws InputError when the target exists and force is false.
  OutputDirectory(std::filesystem::path target, bool force);
  ~OutputDirectory();  // removes the temporary directory if commit() was not reached
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  void write(const std::string& name, const std::string& contents);
  // Where files are staged until commit(): for writers that produce files themselves (gnuplot).
  const std::filesystem::path& staging_path() const { return staging_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> made_parents_;  // deepest first
  bool force_;
  bool committed_ = false;
};

}  // namespace hexapod::io
