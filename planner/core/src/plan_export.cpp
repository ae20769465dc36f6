#include "hallux/planner/plan_export.hpp"

#include <cmath>
#include <sstream>
#include <vector>

namespace hallux::planner {
namespace {

// Initial feet, then every foothold in step order.
std::vector<Foothold> all_footholds(const WalkingPlan& plan) {
  std::vector<Foothold> f = plan.feet_before(0);
  for (const Footstep& s : plan.steps()) f.push_back(s.foothold);
  return f;
}

}  // namespace

void write_plan_csv(std::ostream& out, const WalkingPlan& plan, double t0, double t1, double dt) {
  out << "t,xi_x,xi_y,xi_dot_x,xi_dot_y,cmp_x,cmp_y,support,swing_side,swing_phase,swing_x,swing_y,swing_z\n";
  out.precision(9);
  const long n = std::lround((t1 - t0) / dt);
  for (long i = 0; i <= n; ++i) {
    const double t = t0 + i * dt;
    const PlanSample s = plan.sample(t);
    out << t << ',' << s.icp.xi.x() << ',' << s.icp.xi.y() << ',' << s.icp.xi_dot.x() << ',' << s.icp.xi_dot.y() << ','
        << s.icp.cmp.x() << ',' << s.icp.cmp.y() << ',' << s.support << ',' << s.swing_side << ',' << s.swing_phase
        << ',' << s.swing.position.x() << ',' << s.swing.position.y() << ',' << s.swing.position.z() << '\n';
  }
}

void write_footholds_csv(std::ostream& out, const WalkingPlan& plan) {
  out << "index,side,x,y,yaw,entry_x,entry_y,exit_x,exit_y\n";
  out.precision(9);
  int i = 0;
  for (const Foothold& f : all_footholds(plan)) {
    const Eigen::Vector2d e = plan.entry_cmp(f), x = plan.exit_cmp(f);
    out << i++ - 2 << ',' << f.side << ',' << f.position.x() << ',' << f.position.y() << ',' << f.yaw << ',' << e.x()
        << ',' << e.y() << ',' << x.x() << ',' << x.y() << '\n';
  }
}

void write_outlines_csv(std::ostream& out, const WalkingPlan& plan) {
  out << "x,y\n";
  out.precision(9);
  for (const Foothold& f : all_footholds(plan)) {
    const FootCmpOffsets& c = plan.setup().cmp[f.side];
    const double w = c.sole_half_width;
    const Eigen::Vector2d corners[5] = {
        {c.sole_back, -w}, {c.sole_front, -w}, {c.sole_front, w}, {c.sole_back, w}, {c.sole_back, -w}};
    for (const auto& p : corners) {
      const Eigen::Vector2d q = f.to_world(p);
      out << q.x() << ',' << q.y() << '\n';
    }
    out << "\n";
  }
}

std::string gnuplot_script(const std::string& png, const std::string& plan_csv, const std::string& footholds_csv,
                           const std::string& outlines_csv, const std::string& title) {
  std::ostringstream s;
  s << "# hallux plan plot: gnuplot "
    << "this_file\n"
    << "set terminal pngcairo size 1400,1000 font ',10'\n"
    << "set output '" << png << "'\n"
    << "set datafile separator ','\n"
    << "set key autotitle columnhead noenhanced\n"
    << "set multiplot layout 3,1 title '" << title << "' noenhanced\n"
    << "set size ratio -1\nset grid\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
    << "set key outside right\n"
    << "plot '" << outlines_csv << "' using 1:2 with lines lc rgb 'gray40' title 'sole contact polygon', \\\n"
    << "     '" << footholds_csv << "' using 6:7 with points pt 7 ps 1.2 lc rgb 'blue' title 'entry CMP', \\\n"
    << "     '" << footholds_csv << "' using 8:9 with points pt 7 ps 1.2 lc rgb 'dark-green' title 'exit CMP', \\\n"
    << "     '" << plan_csv << "' using 6:7 with lines lw 1.5 lc rgb 'orange' title 'CMP ref', \\\n"
    << "     '" << plan_csv << "' using 2:3 with lines lw 2 lc rgb 'red' title 'ICP ref'\n"
    << "set size noratio\nset xlabel 't (s)'\n"
    << "set ylabel 'x (m)'\n"
    << "plot '" << plan_csv << "' using 1:2 with lines lw 2 lc rgb 'red' title 'ICP x', \\\n"
    << "     '" << plan_csv << "' using 1:6 with lines lc rgb 'orange' title 'CMP x', \\\n"
    << "     '" << plan_csv << "' using 1:($13*10) with lines lc rgb 'gray50' title 'swing z x10'\n"
    << "set ylabel 'y (m)'\n"
    << "plot '" << plan_csv << "' using 1:3 with lines lw 2 lc rgb 'red' title 'ICP y', \\\n"
    << "     '" << plan_csv << "' using 1:7 with lines lc rgb 'orange' title 'CMP y', \\\n"
    << "     '" << plan_csv << "' using 1:($8/20) with steps lc rgb 'gray50' title 'support/20'\n"
    << "unset multiplot\n";
  return s.str();
}

}  // namespace hallux::planner
