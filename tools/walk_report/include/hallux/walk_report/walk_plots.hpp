// The paper's Figs. 4-6 as PNGs, drawn by gnuplot (an external program, so
// the build needs no plotting library) from the walk-<label>.csv files.
// Each figure's script is left beside it (cd OUT && gnuplot fig4.gp redraws it).
#pragma once

#include <string>
#include <vector>

#include "hallux/walk_report/model_run.hpp"
#include "hallux/walk_report/report_tables.hpp"

namespace hallux::walk_report {

// The gnuplot PNG terminal to use: "pngcairo" if it works, else "png";
// empty if gnuplot is not installed or has neither.
std::string png_terminal();

struct PlotResult {
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // figures not drawn and why, gnuplot warnings
};

// Draws the runs labelled "toe" and "flat" (others are left out).  Needs
// walk-<label>.csv of every run in out_dir already.  Throws
// std::runtime_error with gnuplot's message if a figure cannot be drawn.
PlotResult write_figures(const std::string& out_dir, const std::vector<ModelRun>& runs, const std::string& terminal);

}  // namespace hallux::walk_report
