// The hallux-add-toes command line, callable from tests.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace hallux::toes {

// args excludes the program name.  Returns the process exit code: 0 on
// success, 1 on a bad input file or model, 2 on a bad command line.
int run_add_toes(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace hallux::toes
