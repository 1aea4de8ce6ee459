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
    throw InputError(target_.string() + " exists: pass --force to replace it, or --out NEWDIR");
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    made_parents_.push_back(p);
  // The destructor does not run when the constructor throws: undo the parents made here.
  const auto fail = [this](const std::string& message) {
    std::error_code ignored;
    for (const fs::path& p : made_parents_) fs::remove(p, ignored);
    throw InputError(message);
  };
  for (auto p = made_parents_.rbegin(); p != made_parents_.rend(); ++p)
    if (!fs::create_directory(*p, ec) && !fs::is_directory(*p))
      fail(target_.string() + ": cannot create its parent directory " + p->string() + ": " +
           ec.message());
  if (!fs::is_directory(parent, ec))
    fail(target_.string() + ": " + parent.string() + " is not a directory");
  std::string staging_name = ".";
  staging_name.append(target_.filename().string()).append(".tmp-").append(std::to_string(getpid()));
  staging_ = parent / staging_name;
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec))
    fail(staging_.string() + ": cannot create: " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  for (const fs::path& p : made_parents_) fs::remove(p, ec);  // only while empty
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
