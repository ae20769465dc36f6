#pragma once
// Per-part controller tick times over a run, printed as p50/p99 (figures,
// not checks: they depend on the machine and its load).  The tick's thread
// CPU time leaves out the time other processes took the core.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "hallux/controller/walking_controller.hpp"

namespace hallux::walk {

class TickTiming {
 public:
  void add(const controller::WalkingController& c) {
    const controller::ControllerOutput& out = c.output();
    const controller::WholeBodyDiagnostics& d = c.diagnostics();
    const double parts[kParts] = {out.dynamics_us, out.walking_us,   d.kinematics_us,
                                  d.qp_build_us,   d.qp_us,          d.id_us,
                                  out.total_us,    out.total_cpu_us, static_cast<double>(d.qp_iterations)};
    for (int i = 0; i < kParts; ++i) part_[i].push_back(parts[i]);
  }
  void print(const char* title) const {
    static const char* names[kParts] = {"dynamics",        "walking layer", "kinematics",
                                        "qp build",        "qp solve",      "inverse dynamics",
                                        "controller tick", "  thread CPU",  "qp iterations"};
    std::printf("%s (%zu ticks)\n%-20s %10s %10s\n", title, part_[0].size(), "us", "p50", "p99");
    for (int i = 0; i < kParts; ++i)
      std::printf("%-20s %10.1f %10.1f\n", names[i], percentile(part_[i], 0.5), percentile(part_[i], 0.99));
  }

 private:
  static constexpr int kParts = 9;
  static double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  }
  std::vector<double> part_[kParts];
};

}  // namespace hallux::walk
