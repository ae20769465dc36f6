#include "hallux/sweep/sweep_grid.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "hallux/model/model_files.hpp"

namespace hallux::sweep {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

std::string file_safe(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-' || c == '='))
      c = '_';
  return out;
}

}  // namespace

Axis parse_axis(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SweepError("--grid '" + text + "': expected KEY=V1,V2,..., e.g. step_length=0.4,0.5,0.6");
  Axis a{text.substr(0, eq), split(text.substr(eq + 1), ',')};
  check_key(a.key);
  std::set<std::string> seen;
  for (const std::string& v : a.values) {
    if (v.empty()) throw SweepError("--grid '" + text + "': an empty value (two commas, or one at an end)");
    if (!seen.insert(v).second) throw SweepError("--grid '" + text + "': value '" + v + "' given twice");
  }
  return a;
}

std::vector<std::string> parse_models(const std::string& text) {
  const std::vector<std::string> models = split(text, ',');
  std::set<std::string> seen;
  for (const std::string& m : models) {
    if (m.empty()) throw SweepError("--model '" + text + "': an empty model name");
    if (!seen.insert(m).second) throw SweepError("--model '" + text + "': '" + m + "' given twice");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(model::resolve_model(m), ec))
      throw SweepError("--model '" + m + "': not flat, toe or a URDF file that exists");
  }
  return models;
}

std::string WalkSpec::name() const {
  std::string n = file_safe(model);
  for (const Setting& s : axes) n += "-" + file_safe(s.first + "=" + s.second);
  return n;
}

std::vector<Setting> WalkSpec::settings() const {
  std::vector<Setting> all = fixed;
  all.insert(all.end(), axes.begin(), axes.end());
  return all;
}

std::vector<WalkSpec> expand(const std::vector<std::string>& models, const std::vector<Axis>& axes,
                             const std::vector<Setting>& fixed) {
  std::set<std::string> keys;
  for (const Axis& a : axes)
    if (!keys.insert(a.key).second) throw SweepError("--grid " + a.key + " given twice: give one list of values");
  for (const Setting& s : fixed)
    if (keys.count(s.first)) throw SweepError(s.first + " is both a --grid axis and a --set value");
  size_t combinations = 1;
  for (const Axis& a : axes) combinations *= a.values.size();
  std::vector<WalkSpec> walks;
  std::set<std::string> names;
  for (const std::string& model : models) {
    for (size_t c = 0; c < combinations; ++c) {
      WalkSpec w;
      w.index = static_cast<int>(walks.size());
      w.model = model;
      w.fixed = fixed;
      size_t rest = c;
      std::vector<Setting> reversed;
      for (auto a = axes.rbegin(); a != axes.rend(); ++a) {
        reversed.push_back({a->key, a->values[rest % a->values.size()]});
        rest /= a->values.size();
      }
      w.axes.assign(reversed.rbegin(), reversed.rend());
      try {
        walk_options(model, w.settings());
      } catch (const SweepError& e) {
        throw SweepError("walk " + w.name() + ": " + e.what());
      }
      if (!names.insert(w.name()).second)
        throw SweepError("two walks would be named " + w.name() +
                         " (values that differ only in characters "
                         "a file name cannot hold)");
      walks.push_back(w);
    }
  }
  return walks;
}

std::vector<std::string> walk_arguments(const std::string& out_dir, const WalkSpec& w, bool keep_lcm_log) {
  std::vector<std::string> args = {"--out", out_dir, "--index", std::to_string(w.index), "--model", w.model};
  for (const Setting& s : w.fixed) args.insert(args.end(), {"--set", s.first + "=" + s.second});
  for (const Setting& s : w.axes) args.insert(args.end(), {"--axis", s.first + "=" + s.second});
  if (!keep_lcm_log) args.push_back("--no-lcm-log");
  return args;
}

std::string shell_line(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) {
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::string("._+-=/,:@%").find(c) != std::string::npos;
    });
    std::string q = w;
    if (!plain) {
      q = "'";
      for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      q += "'";
    }
    line += (line.empty() ? "" : " ") + q;
  }
  return line;
}

}  // namespace hallux::sweep
