#pragma once
// The files the page is made of: its own HTML, CSS and JavaScript (from
// tools/view/web, compiled into the program), and three.js with its orbit
// controls from Debian's libjs-three, read when the page is written.

#include <map>
#include <string>

namespace hallux::view {

// The page's own files by base name ("page.html", "main.js", ...), generated
// by embed_web.cmake.
const std::map<std::string, std::string>& web_files();
// One of them; throws std::logic_error for a name the build did not embed.
const std::string& web_file(const std::string& name);

struct ThreeJs {
  std::string dir;
  std::string core;            // three.min.js
  std::string orbit_controls;  // examples/js/controls/OrbitControls.js
};

inline constexpr const char* kThreeJsDir = "/usr/share/javascript/three";

// Throws ViewError naming the missing file and the package to install.
ThreeJs load_three_js(const std::string& dir = kThreeJsDir);

}  // namespace hallux::view
