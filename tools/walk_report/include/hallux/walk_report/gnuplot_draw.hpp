#pragma once
// gnuplot plumbing of the report's figures (and hallux-sweep's): quoting, running a script,
// the models' colours.
#include <string>

#include "hallux/walk_report/walk_plots.hpp"

namespace hallux::walk_report {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string gp_quoted(const std::string& s);
// For the shell: single quotes, a quote inside closed, escaped, reopened.
std::string sh_quoted(const std::string& s);
// Output and exit status of a shell command.
int run_capture(const std::string& command, std::string& output);
// Paper's colours: toe model red, flat-foot model blue.
const char* model_colour(const std::string& label);
// Writes `name`.gp, runs gnuplot on it in out_dir, checks `name`.png exists;
// adds the figure (or gnuplot's warnings) to `result`.
void draw(const std::string& out_dir, const std::string& name, const std::string& script, PlotResult& result,
          const std::string& caption);

}  // namespace hallux::walk_report
