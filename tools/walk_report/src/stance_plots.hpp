#pragma once
// The report's stance figure: each model's mean stance (vertical and
// fore-aft GRF in body weights against % stance, every clean stance of both
// feet thin) over the human mean +- SD band.
#include <string>
#include <vector>

#include "hallux/walk_report/model_run.hpp"
#include "hallux/walk_report/walk_plots.hpp"

namespace hallux::walk_report {

// Writes stance-LABEL.csv per run and stance.png (+ stance.gp) in out_dir.
void draw_stance_figure(const std::string& out_dir, const std::vector<const ModelRun*>& runs,
                        const std::string& terminal, PlotResult& result);

}  // namespace hallux::walk_report
