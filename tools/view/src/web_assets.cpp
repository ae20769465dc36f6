#include "hallux/view/web_assets.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hallux/view/view_error.hpp"

namespace hallux::view {
namespace {

std::string read_package_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ViewError("cannot read '" + path + "' (" + std::strerror(errno) +
                    "): the page inlines three.js from Debian's libjs-three; install it (apt-get install "
                    "libjs-three) or pass --three-dir DIR");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

const std::string& web_file(const std::string& name) {
  const auto it = web_files().find(name);
  if (it == web_files().end()) throw std::logic_error("hallux-view: web file '" + name + "' was not embedded");
  return it->second;
}

ThreeJs load_three_js(const std::string& dir) {
  ThreeJs t;
  t.dir = dir;
  t.core = read_package_file(dir + "/three.min.js");
  t.orbit_controls = read_package_file(dir + "/examples/js/controls/OrbitControls.js");
  return t;
}

}  // namespace hallux::view
