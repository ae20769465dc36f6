#pragma once
// The output file, written to a temporary file beside it and renamed when
// complete, so a failed run never leaves half a page (the temporary is
// removed).  Opening it first finds an unwritable path before any work.

#include <fstream>
#include <string>

namespace hallux::view {

class PendingFile {
 public:
  // Throws ViewError naming the path and the fix.
  explicit PendingFile(const std::string& path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  // Writes `text` and renames the temporary to the path; throws ViewError.
  void commit(const std::string& text);

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

}  // namespace hallux::view
