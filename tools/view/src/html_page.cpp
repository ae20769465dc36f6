#include "hallux/view/html_page.hpp"

#include <algorithm>
#include <cctype>

#include "hallux/view/view_error.hpp"

namespace hallux::view {
namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Inline script text must not contain "</script" (any case): the HTML
// parser would end the element there.
const std::string& checked_script(const std::string& name, const std::string& text) {
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos)
    throw ViewError("script '" + name + "' contains \"</script\" and cannot be inlined");
  return text;
}

// '<' occurs in JSON only inside strings, where \u003c means the same: no
// "</script>" or "<!--" can then end or confuse the data element.
std::string script_safe_json(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string fill(const std::string& token, const std::string& title, const std::string& data_json,
                 const ThreeJs& three) {
  if (token == "title") return html_escape(title);
  if (token == "data") return script_safe_json(data_json);
  if (token == "three")
    return "/* three.js r111 and OrbitControls (MIT licence), from Debian's libjs-three, " + three.dir + " */\n" +
           checked_script("three.min.js", three.core) + "\n" + checked_script("OrbitControls.js", three.orbit_controls);
  const auto space = token.find(' ');
  const std::string kind = token.substr(0, space), name = space == std::string::npos ? "" : token.substr(space + 1);
  if (kind == "style") return web_file(name);
  if (kind == "script") return "/* " + name + " */\n" + checked_script(name, web_file(name));
  throw ViewError("page.html: unknown placeholder {{" + token + "}}");
}

}  // namespace

std::string make_html(const std::string& title, const std::string& data_json, const ThreeJs& three) {
  const std::string& page = web_file("page.html");
  std::string out;
  out.reserve(page.size() + data_json.size() + three.core.size() + (1 << 20));
  size_t at = 0;
  while (true) {
    const size_t open = page.find("{{", at);
    if (open == std::string::npos) break;
    const size_t close = page.find("}}", open);
    if (close == std::string::npos) throw ViewError("page.html: unclosed {{ at byte " + std::to_string(open));
    out.append(page, at, open - at);
    out += fill(page.substr(open + 2, close - open - 2), title, data_json, three);
    at = close + 2;
  }
  out.append(page, at, std::string::npos);
  return out;
}

}  // namespace hallux::view
