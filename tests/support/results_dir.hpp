// For tests of the results-directory writers (io/*_results.hpp): a fresh scratch directory, the
// names of the files in a directory, and gnuplot hidden from the writers (PATH emptied for the
// scope) so that no figure is rendered and the writers' notes about it can be checked.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace hexapod::support {

// temp_directory_path()/hexapod-<name>-<pid>, removed if it exists (not created).
inline std::filesystem::path fresh_results_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hexapod-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::set<std::string> file_names(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

class WithoutGnuplot {
 public:
  WithoutGnuplot() {
    if (const char* path = std::getenv("PATH")) saved_ = path;
    ::setenv("PATH", "/nonexistent", 1);
  }
  ~WithoutGnuplot() {
    if (saved_)
      ::setenv("PATH", saved_->c_str(), 1);
    else
      ::unsetenv("PATH");
  }
  WithoutGnuplot(const WithoutGnuplot&) = delete;
  WithoutGnuplot& operator=(const WithoutGnuplot&) = delete;

 private:
  std::optional<std::string> saved_;
};

}  // namespace hexapod::support
