#pragma once
// A sweep's results gathered: results.csv (one row per walk) and a heatmap
// per metric, the models side by side, over the first two grid axes (one
// figure per value of any further axis).  Figures are drawn by gnuplot, each
// script and data file left beside its PNG.

#include <string>
#include <vector>

#include "hallux/sweep/walk_record.hpp"

namespace hallux::sweep {

// Where a sweep's walk files go: DIR/walks/NAME.{result,txt,lcmlog}.
std::string walks_dir(const std::string& out_dir);
std::string result_path(const std::string& out_dir, const std::string& name);

// A checksum of the program that runs the walks (FNV-1a over its bytes: it
// tells builds apart, it is no security hash), so a resume can tell whether
// the results already in a directory came from the same build.
std::string build_fingerprint(const std::string& program);

// DIR/sweep.txt: the build that runs the walks (`build`, a fingerprint) and
// the sweep's walks, one a line (index, name, model, settings).  SweepError
// when DIR already lists other walks or settings, or its results came from
// another build (a resume must be the same sweep, walked by the same code).
void write_sweep_list(const std::string& out_dir, const std::vector<WalkSpec>& walks, const std::string& build);
// Names of the walks DIR/sweep.txt lists that have no record in `records`
// (none when there is no sweep.txt).
std::vector<std::string> missing_walks(const std::string& out_dir, const std::vector<WalkRecord>& records);

// Every DIR/walks/*.result, in index order (then by name).  Throws
// SweepError for a result that does not read, or for none at all.
std::vector<WalkRecord> read_records(const std::string& out_dir);

// Columns: name, model, the --set keys, the axis keys, every metric.
void write_results_csv(const std::string& path, const std::vector<WalkRecord>& records);

struct HeatmapResult {
  std::vector<std::string> figures;  // PNG paths
  std::vector<std::string> notes;    // what was not drawn, and why
};
// Metrics drawn: every one of metric_list() but the text ones (outcome, message).  `terminal` as
// walk_report::png_terminal() gives it; empty: no figures, a note says why.
HeatmapResult write_heatmaps(const std::string& out_dir, const std::vector<WalkRecord>& records,
                             const std::string& terminal);

}  // namespace hallux::sweep
