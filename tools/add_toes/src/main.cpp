// hallux-add-toes: see --help and plant/models/README.md.
#include <iostream>
#include <string>
#include <vector>

#include "hallux/toes/cli.hpp"

int main(int argc, char** argv) {
  return hallux::toes::run_add_toes(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
