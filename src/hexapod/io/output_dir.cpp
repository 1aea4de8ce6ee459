#include "hexapod/io/output_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "hexapod/io/input_error.hpp"

namespace hexapod::io {
namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(fs::path target, bool force)
    : target_(std::move(target)), force_(force) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  if (fs::exists(target_, ec) && !force_)
    throw InputError(target_.string() + ": already exists; choose another --out or add --force");
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError(target_.string() + ": parent directory " + parent.string() +
                     " does not exist");
  std::string staging_name = ".";
  staging_name.append(target_.filename().string()).append(".tmp-").append(std::to_string(getpid()));
  staging_ = parent / staging_name;
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec))
    throw InputError(staging_.string() + ": cannot create: " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDirectory::write(const std::string& name, const std::string& contents) {
  const fs::path path = staging_ / name;
  std::ofstream out(path, std::ios::binary);
  out << contents;
  out.close();
  if (!out) throw InputError(path.string() + ": cannot write");
}

void OutputDirectory::commit() {
  std::error_code ec;
  if (force_) fs::remove_all(target_, ec);
  fs::rename(staging_, target_, ec);
  if (ec) throw InputError(target_.string() + ": cannot create: " + ec.message());
  committed_ = true;
}

}  // namespace hexapod::io
