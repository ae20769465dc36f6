#pragma once
// A plan as text for people: CSV tables of the sampled reference and of the
// footholds, and a gnuplot script that draws them (top view of the feet with
// their CMP way-points, ICP and CMP paths; x and y over time).  Streams only:
// the caller opens the files and runs gnuplot.

#include <ostream>
#include <string>

#include "hallux/planner/walking_plan.hpp"

namespace hallux::planner {

// t, ICP, ICP velocity, CMP, support, swing side/phase, swing position: one
// row per dt from t0 to t1.
void write_plan_csv(std::ostream& out, const WalkingPlan& plan, double t0, double t1, double dt);
// index, side, x, y, yaw, entry x/y, exit x/y per foothold (initial feet first).
void write_footholds_csv(std::ostream& out, const WalkingPlan& plan);
// Sole outlines (contact polygon) as closed polylines separated by blank lines.
void write_outlines_csv(std::ostream& out, const WalkingPlan& plan);
// Script plotting the three files above (names as given) into `png`.
std::string gnuplot_script(const std::string& png, const std::string& plan_csv, const std::string& footholds_csv,
                           const std::string& outlines_csv, const std::string& title);

}  // namespace hallux::planner
