#include "hallux/sweep/sweep_collect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "hallux/walk_report/gnuplot_draw.hpp"

namespace hallux::sweep {
namespace fs = std::filesystem;
using walk_report::gp_quoted;
namespace {

// Every metric gets a heatmap but these two, which are text.
bool drawn(const std::string& metric) { return metric != "outcome" && metric != "message"; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Keys in order of first appearance.
template <class Pick>
std::vector<std::string> keys_of(const std::vector<WalkRecord>& records, Pick pick) {
  std::vector<std::string> keys;
  for (const WalkRecord& r : records)
    for (const Setting& s : pick(r))
      if (std::find(keys.begin(), keys.end(), s.first) == keys.end()) keys.push_back(s.first);
  return keys;
}

std::string setting(const std::vector<Setting>& settings, const std::string& key) {
  for (const Setting& s : settings)
    if (s.first == key) return s.second;
  return "";
}

// Values of an axis in order of first appearance.
std::vector<std::string> values_of(const std::vector<const WalkRecord*>& records, const std::string& key) {
  std::vector<std::string> values;
  for (const WalkRecord* r : records) {
    const std::string v = setting(r->walk.axes, key);
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  return values;
}

std::string cell_label(const WalkRecord& r, const std::string& metric) {
  const double v = r.number(metric);
  // A walk that fell or ended in an error: its outcome and when.
  const bool fell = r.value("outcome") != "completed";
  if (metric == "completed") return fell ? r.value("outcome") + " " + r.value("end_time") + " s" : "completed";
  char buf[48];
  if (!std::isfinite(v))
    std::snprintf(buf, sizeof buf, "-");
  else
    std::snprintf(buf, sizeof buf, "%.3g%s", v, fell ? "*" : "");
  return buf;
}

}  // namespace

std::string walks_dir(const std::string& out_dir) { return (fs::path(out_dir) / "walks").string(); }

std::string result_path(const std::string& out_dir, const std::string& name) {
  return (fs::path(walks_dir(out_dir)) / (name + ".result")).string();
}

namespace {
std::string list_path(const std::string& out_dir) { return (fs::path(out_dir) / "sweep.txt").string(); }
const char* const kListHeader = "# hallux-sweep: the walks of this directory (index name model settings)";
const char* const kBuildPrefix = "# build: hallux-sweep-walk ";

// DIR/sweep.txt as written: the build it records ("" for a list written
// before builds were recorded) and its walk lines.
struct SweepList {
  std::string build;
  std::vector<std::string> walks;
};

SweepList read_list(const std::string& out_dir) {
  SweepList list;
  std::ifstream in(list_path(out_dir));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(kBuildPrefix, 0) == 0)
      list.build = line.substr(std::string(kBuildPrefix).size());
    else if (!line.empty() && line[0] != '#')
      list.walks.push_back(line);
  }
  return list;
}

std::string list_line(const WalkSpec& w) {
  std::vector<std::string> words = {std::to_string(w.index), w.name(), w.model};
  for (const Setting& s : w.settings()) words.push_back(s.first + "=" + s.second);
  return shell_line(words);
}
}  // namespace

std::string build_fingerprint(const std::string& program) {
  std::ifstream in(program, std::ios::binary);
  if (!in) throw SweepError("cannot read '" + program + "' to fingerprint the build");
  std::uint64_t hash = 14695981039346656037ull;
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<size_t>(i)]);
      hash *= 1099511628211ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void write_sweep_list(const std::string& out_dir, const std::vector<WalkSpec>& walks, const std::string& build) {
  std::vector<std::string> lines;
  for (const WalkSpec& w : walks) lines.push_back(list_line(w));
  std::error_code ec;
  if (fs::exists(list_path(out_dir), ec)) {
    const SweepList recorded = read_list(out_dir);
    if (recorded.walks != lines)
      throw SweepError("'" + out_dir +
                       "' holds another sweep (its sweep.txt lists other walks or settings): give "
                       "another --out, or delete the directory to start again");
    if (recorded.build == build) return;
    throw SweepError("'" + out_dir + "' holds the results of another build of hallux-sweep-walk (" +
                     (recorded.build.empty() ? std::string("not recorded") : "fingerprint " + recorded.build) +
                     ", this one " + build +
                     "): resuming would mix its outcomes with this build's; give another --out, or delete the "
                     "directory to start again");
  }
  std::ofstream out(list_path(out_dir));
  out << kListHeader << "\n" << kBuildPrefix << build << "\n";
  for (const std::string& l : lines) out << l << "\n";
  if (!out.flush()) throw SweepError("cannot write '" + list_path(out_dir) + "'");
}

std::vector<std::string> missing_walks(const std::string& out_dir, const std::vector<WalkRecord>& records) {
  std::set<std::string> have;
  for (const WalkRecord& r : records) have.insert(r.walk.name());
  std::vector<std::string> missing;
  for (const std::string& line : read_list(out_dir).walks) {
    std::istringstream words(line);
    std::string index, name;
    words >> index >> name;
    if (!have.count(name)) missing.push_back(name);
  }
  return missing;
}

std::vector<WalkRecord> read_records(const std::string& out_dir) {
  const std::string dir = walks_dir(out_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw SweepError("'" + out_dir + "' has no walks/ directory: is it a hallux-sweep --out directory?");
  std::vector<WalkRecord> records;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".result") records.push_back(read_record(entry.path().string()));
  if (records.empty()) throw SweepError("no walk results (*.result) in '" + dir + "' yet");
  std::sort(records.begin(), records.end(), [](const WalkRecord& a, const WalkRecord& b) {
    return a.walk.index != b.walk.index ? a.walk.index < b.walk.index : a.walk.name() < b.walk.name();
  });
  return records;
}

void write_results_csv(const std::string& path, const std::vector<WalkRecord>& records) {
  const std::vector<std::string> fixed = keys_of(records, [](const WalkRecord& r) { return r.walk.fixed; });
  const std::vector<std::string> axes = keys_of(records, [](const WalkRecord& r) { return r.walk.axes; });
  std::ofstream out(path);
  if (!out) throw SweepError("cannot write '" + path + "'");
  out << "name,model";
  for (const std::string& k : fixed) out << ',' << csv_field(k);
  for (const std::string& k : axes) out << ',' << csv_field(k);
  for (const MetricInfo& m : metric_list()) out << ',' << m.name;
  out << '\n';
  for (const WalkRecord& r : records) {
    out << csv_field(r.walk.name()) << ',' << csv_field(r.walk.model);
    for (const std::string& k : fixed) out << ',' << csv_field(setting(r.walk.fixed, k));
    for (const std::string& k : axes) out << ',' << csv_field(setting(r.walk.axes, k));
    for (const std::string& v : r.values) out << ',' << csv_field(v);
    out << '\n';
  }
  if (!out.flush()) throw SweepError("cannot write '" + path + "' (disk full?)");
}

HeatmapResult write_heatmaps(const std::string& out_dir, const std::vector<WalkRecord>& records,
                             const std::string& terminal) {
  HeatmapResult result;
  if (terminal.empty()) {
    result.notes.push_back("no heatmaps: gnuplot with a PNG terminal is not installed (apt-get install gnuplot-nox)");
    return result;
  }
  const std::vector<std::string> axes = keys_of(records, [](const WalkRecord& r) { return r.walk.axes; });
  std::vector<std::string> models;
  for (const WalkRecord& r : records)
    if (std::find(models.begin(), models.end(), r.walk.model) == models.end()) models.push_back(r.walk.model);
  // Figures: one per combination of the axes after the first two.
  std::map<std::string, std::vector<const WalkRecord*>> pages;
  std::vector<std::string> page_order;
  for (const WalkRecord& r : records) {
    std::string page;
    for (size_t k = 2; k < axes.size(); ++k) page += "-" + axes[k] + "=" + setting(r.walk.axes, axes[k]);
    for (char& c : page)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string("._+-=").find(c) != std::string::npos)) c = '_';
    if (!pages.count(page)) page_order.push_back(page);
    pages[page].push_back(&r);
  }
  const std::string x_key = axes.size() > 0 ? axes[0] : "", y_key = axes.size() > 1 ? axes[1] : "";
  for (const MetricInfo& mi : metric_list()) {
    const std::string metric = mi.name;
    if (!drawn(metric)) continue;
    for (const std::string& page : page_order) {
      const std::vector<const WalkRecord*>& rs = pages[page];
      const std::vector<std::string> xs = x_key.empty() ? std::vector<std::string>{""} : values_of(rs, x_key);
      const std::vector<std::string> ys = y_key.empty() ? std::vector<std::string>{""} : values_of(rs, y_key);
      double lo = INFINITY, hi = -INFINITY;
      for (const WalkRecord* r : rs) {
        const double v = r->number(metric);
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
      const std::string name = "heatmap-" + metric + page;
      if (!std::isfinite(lo)) {
        result.notes.push_back(name + ": no walk has a " + metric + " value");
        continue;
      }
      const bool completed_map = metric == "completed";
      if (completed_map) lo = 0.0, hi = 1.0;  // red fell, green completed, whatever the page holds
      bool any_fell = false;
      for (const WalkRecord* r : rs) any_fell = any_fell || r->value("outcome") != "completed";
      std::string meaning = mi.meaning;
      const size_t report = meaning.find(" (report)");
      if (report != std::string::npos) meaning.erase(report);
      if (hi - lo < 1e-12) {
        const double pad = std::max(1e-3, 0.05 * std::abs(lo));
        lo -= pad;
        hi += pad;
      }
      // Data: one block per model (x index, y index, value, label).
      std::ostringstream dat;
      for (const std::string& model : models) {
        dat << "# " << model << "\n";
        for (const WalkRecord* r : rs) {
          if (r->walk.model != model) continue;
          const auto xi = std::find(xs.begin(), xs.end(), x_key.empty() ? "" : setting(r->walk.axes, x_key));
          const auto yi = std::find(ys.begin(), ys.end(), y_key.empty() ? "" : setting(r->walk.axes, y_key));
          const double v = r->number(metric);
          dat << (xi - xs.begin()) << ' ' << (yi - ys.begin()) << ' ';
          if (std::isfinite(v))
            dat << v;
          else
            dat << "NaN";
          dat << " \"" << cell_label(*r, metric) << "\"\n";
        }
        dat << "\n\n";
      }
      auto tics = [](const std::vector<std::string>& values) {
        std::string t = "(";
        for (size_t i = 0; i < values.size(); ++i)
          t += (i ? ", " : "") + gp_quoted(values[i]) + " " + std::to_string(i);
        return t + ")";
      };
      const int width = 80 + 460 * static_cast<int>(models.size());
      const int height = 170 + 46 * static_cast<int>(ys.size());
      std::ostringstream g;
      g << "set terminal " << terminal << " size " << width << "," << std::max(height, 300)
        << (terminal == "pngcairo" ? " font 'sans,10'" : "") << " noenhanced\n"
        << "set output " << gp_quoted(name + ".png") << "\n"
        << "set multiplot layout 1," << models.size() << " title "
        << gp_quoted(metric + (mi.unit[0] ? std::string(" [") + mi.unit + "]" : "") + ": " + meaning +
                     (page.empty() ? "" : "  (" + page.substr(1) + ")") +
                     (completed_map || !any_fell ? "" : "   (* fell or error: of the part walked before)"))
        << "\n"
        << "set xrange [-0.5:" << xs.size() - 0.5 << "]\nset yrange [-0.5:" << ys.size() - 0.5 << "]\n"
        << "set xtics " << tics(xs) << "\nset ytics " << tics(ys) << "\n"
        << "set xlabel " << gp_quoted(x_key) << "\nset ylabel " << gp_quoted(y_key) << "\n"
        << "set cbrange [" << lo << ":" << hi << "]\n"
        << (completed_map ? "set palette defined (0 '#d62728', 1 '#2ca02c')\n"
                          : "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', "
                            "3 '#5ec962', 4 '#fde725')\n")
        << "set style fill solid 1.0 noborder\nset style textbox opaque fillcolor '#ffffff' noborder\nunset key\n";
      for (size_t m = 0; m < models.size(); ++m)
        g << "set title " << gp_quoted(models[m]) << "\nplot " << gp_quoted(name + ".dat") << " index " << m
          << " using 1:2:(0.5):(0.5):3 with boxxyerror fc palette, '' index " << m
          << " using 1:2:4 with labels boxed tc rgb '#000000'\n";
      g << "unset multiplot\n";
      const std::string base = (fs::path(out_dir) / name).string();
      {
        std::ofstream f(base + ".dat");
        if (!f || !(f << dat.str())) throw SweepError("cannot write '" + base + ".dat'");
      }
      walk_report::PlotResult drawn;
      try {
        walk_report::draw(out_dir, name, g.str(), drawn, metric);
      } catch (const std::exception& e) {
        result.notes.push_back(e.what());
        continue;
      }
      for (const std::string& n : drawn.notes) result.notes.push_back(n);
      result.figures.push_back(base + ".png");
    }
  }
  return result;
}

}  // namespace hallux::sweep
