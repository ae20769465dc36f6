#pragma once
// The one error hallux-view reports: what() names the input and the fix.

#include <stdexcept>

namespace hallux::view {

struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hallux::view
