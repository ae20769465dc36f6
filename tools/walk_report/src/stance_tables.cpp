#include "stance_tables.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace hallux::walk_report {
namespace {

std::string num(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string at(const grf::Point& p) { return num(p.value, 2) + " @ " + num(p.percent, 0); }

}  // namespace

void write_stance_section(std::ostream& md, const ModelRun& r) {
  const StanceSummary& s = r.metrics.stance;
  md << "Body weight " << num(s.body_weight_n, 1) << " N (" << s.body_weight_source << ").  ";
  if (s.stances.empty()) {
    md << "No clean stance.\n\n";
    return;
  }
  md << s.stances.size() << " clean stances:\n\n"
     << "| foot | on .. off [s] | F1 [BW] @ % | valley @ % | F2 @ % | braking @ % | propulsion @ % | crossover [%] "
        "| impulses [BW s] | raw peak [BW] @ % | transient [BW] | lift-off load [BW] | CoP travel [m] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StanceMetrics& m : s.stances)
    md << "| " << (m.side == 0 ? "left" : "right") << " | " << num(m.t_on, 3) << " .. " << num(m.t_off, 3) << " | "
       << at(m.points.f1) << " | " << at(m.points.valley) << " | " << at(m.points.f2) << " | " << at(m.points.braking)
       << " | " << at(m.points.propulsive) << " | " << num(m.points.crossover_percent, 0) << " | "
       << num(m.braking_impulse, 3) << " / " << num(m.propulsive_impulse, 3) << " | " << num(m.raw_peak_bw, 2) << " @ "
       << num(m.raw_peak_percent, 0) << " | " << num(m.transient_bw, 2) << " | " << num(m.liftoff_load_bw, 3) << " | "
       << num(m.cop_travel_m, 3) << " |\n";
  md << "\nMean stance: F1 " << at(s.mean_points.f1) << ", valley " << at(s.mean_points.valley) << ", F2 "
     << at(s.mean_points.f2) << ", braking " << at(s.mean_points.braking) << ", propulsion "
     << at(s.mean_points.propulsive) << " (BW @ % stance); RMS from the human mean " << num(s.rms_vertical_bw, 3)
     << " BW vertical, " << num(s.rms_fore_aft_bw, 3) << " BW fore-aft.\n\n";
}

void write_stance_definitions(std::ostream& md, const MetricOptions& o) {
  md << "* **Stances** (gait-lab method, docs/human-grf.md): a foot is in stance while its raw vertical force "
        "(sole + toe link) exceeds 20 N, gaps up to 0.1 s joined (a heel bouncing once after touchdown); a "
        "**clean stance** starts and ends inside the analysed part (the standing start and end are not "
        "stances).  Forces are in body weights (BW; the mean ground force of the standing start unless "
        "--body-mass is given), time in % of the stance.\n"
     << "* **Characteristic points** on the force low-passed at 20 Hz (4th-order zero-lag Butterworth): F1 = "
        "max vertical in 0-50 %, F2 = max in 50-100 %, valley = min between; braking = min fore-aft in 0-60 %, "
        "propulsion = max in 40-100 %, crossover = last braking-to-propulsion sign change between them; "
        "braking / propulsive impulse = integral of the negative / positive filtered fore-aft force.\n"
     << "* **Raw peak**: largest unfiltered vertical force of the stance; **transient**: largest unfiltered minus "
        "filtered vertical force in the first "
     << num(100.0 * o.stance.transient_fraction, 0)
     << " % (the heel-strike transient, kept apart from F1); **lift-off load**: largest unfiltered vertical "
        "force in the last "
     << num(1e3 * o.stance.liftoff_window_s, 0)
     << " ms before the foot leaves; **CoP travel**: centre of pressure (world x) at 90 % minus at 10 % of "
        "stance (> 0: heel to toe).\n"
     << "* **Largest raw vertical force**: of either foot after t = " << num(o.stance.skip_s, 1)
     << " s over the analysed part.  **RMS from people**: the mean stance profile against the mean of 39 human "
        "stances (docs/human-grf.md) over 101 points; for scale, one person's stance is 0.04-0.09 BW RMS from "
        "other people's mean vertically and 0.01-0.035 fore-aft.\n"
     << "* **Cost of transport**: positive joint work / (body weight x distance walked), dimensionless.\n";
}

}  // namespace hallux::walk_report
