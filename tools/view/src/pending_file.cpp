#include "hallux/view/pending_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "hallux/view/view_error.hpp"

namespace hallux::view {
namespace fs = std::filesystem;

PendingFile::PendingFile(const std::string& path) : path_(path), tmp_(path + ".tmp" + std::to_string(::getpid())) {
  if (path.empty()) throw ViewError("--out: no output file given; pass --out FILE.html");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw ViewError("--out '" + path + "' is a directory; give a file name, e.g. " +
                    (fs::path(path) / "walks.html").string());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw ViewError("cannot write --out '" + path + "' (" + std::strerror(errno) +
                    "); give a path in an existing, writable directory");
}

PendingFile::~PendingFile() {
  if (done_) return;
  out_.close();
  std::remove(tmp_.c_str());
}

void PendingFile::commit(const std::string& text) {
  out_ << text;
  out_.close();
  if (!out_) throw ViewError("writing '" + tmp_ + "' failed (disk full?)");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw ViewError("cannot rename '" + tmp_ + "' to '" + path_ + "': " + std::strerror(errno));
  done_ = true;
}

}  // namespace hallux::view
