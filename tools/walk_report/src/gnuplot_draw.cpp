#include "hallux/walk_report/gnuplot_draw.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace hallux::walk_report {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string gp_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// For the shell: single quotes, a quote inside closed, escaped, reopened.
std::string sh_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Output and exit status of a shell command.
int run_capture(const std::string& command, std::string& output) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  return pclose(pipe);
}

// Paper's colours: toe model red, flat-foot model blue.
const char* model_colour(const std::string& label) { return label == "toe" ? "#d62728" : "#1f77b4"; }
// Writes `name`.gp, runs gnuplot on it in out_dir, checks `name`.png exists.
void draw(const std::string& out_dir, const std::string& name, const std::string& script, PlotResult& result,
          const std::string& caption) {
  const std::string gp = out_dir + "/" + name + ".gp", png = out_dir + "/" + name + ".png";
  {
    std::ofstream f(gp);
    if (!f || !(f << script)) throw std::runtime_error("cannot write '" + gp + "'");
  }
  std::remove(png.c_str());  // a stale figure must not pass for a new one
  std::string output;
  const int status = run_capture("cd " + sh_quoted(out_dir) + " && gnuplot " + name + ".gp 2>&1", output);
  struct stat st {};
  if (status != 0 || stat(png.c_str(), &st) != 0 || st.st_size == 0)
    throw std::runtime_error("gnuplot could not draw '" + png + "' from " + name +
                             ".gp: " + (output.empty() ? "no output" : output.substr(0, output.find('\n'))));
  if (!output.empty()) result.notes.push_back(name + ".gp: gnuplot said: " + output.substr(0, output.find('\n')));
  result.figures.push_back({name + ".png", caption});
}

}  // namespace hallux::walk_report
