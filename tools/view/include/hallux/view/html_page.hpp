#pragma once
// The page: web/page.html with its placeholders filled.  Everything is
// inlined, so the file opens offline from anywhere:
//   {{title}}          the page title (HTML-escaped)
//   {{style NAME}}     a CSS file of web/
//   {{script NAME}}    a JavaScript file of web/
//   {{three}}          three.js and its orbit controls
//   {{data}}           the JSON document (page_data), in a non-executed script

#include <string>

#include "hallux/view/web_assets.hpp"

namespace hallux::view {

// Throws ViewError for an unknown placeholder or for content that would end
// its <script> element early.
std::string make_html(const std::string& title, const std::string& data_json, const ThreeJs& three);

}  // namespace hallux::view
