#pragma once
// One exception type for everything the GRF reader refuses, so a program can
// print e.what() as the whole story: each message is one sentence naming the
// file (and column) and what to do about it.
#include <stdexcept>
#include <string>

namespace hallux::grf {

class GrfError : public std::runtime_error {
 public:
  explicit GrfError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace hallux::grf
