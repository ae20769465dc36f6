#pragma once
// Per-part controller tick times over a run, printed as p50/p99 (figures,
// not checks: they depend on the machine and its load).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "hallux/controller/whole_body_controller.hpp"

namespace hallux::tools {

class TickTiming {
 public:
  void add(const controller::ControllerOutput& out) {
    part_[0].push_back(out.dynamics_us);
    part_[1].push_back(out.qp_build_us);
    part_[2].push_back(out.qp_us);
    part_[3].push_back(out.id_us);
    part_[4].push_back(out.total_us);
    part_[5].push_back(out.qp_iterations);
  }
  void print(const char* title) const {
    static const char* names[6] = {"dynamics", "qp build", "qp solve", "inverse dynamics", "controller tick",
                                   "qp iterations"};
    std::printf("%s (%zu ticks)\n%-20s %10s %10s\n", title, part_[0].size(), "us", "p50", "p99");
    for (int i = 0; i < 6; ++i)
      std::printf("%-20s %10.1f %10.1f\n", names[i], percentile(part_[i], 0.5), percentile(part_[i], 0.99));
  }

 private:
  static double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  }
  std::vector<double> part_[6];
};

}  // namespace hallux::tools
