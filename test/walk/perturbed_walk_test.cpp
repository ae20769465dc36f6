// The paper's walk with one thing changed at a time (ICP gain, toe spring,
// knee weight, swing time) completes at the plant's one-tick step
// (--implicit-stiffness), the toe model (the one whose walks fell at an
// explicit 1 ms step): the set docs/RESULTS.md ("Robustness of the walk") ran
// at the 1/3 ms step.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

struct Perturbation {
  std::string name;
  std::function<void(walk::WalkOptions&)> apply;
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const std::vector<Perturbation>& perturbations() {
  static const std::vector<Perturbation> all = [] {
    std::vector<Perturbation> p;
    for (double k : {2.45, 2.49, 2.5, 2.52})
      p.push_back({"k_icp_" + number(k), [k](walk::WalkOptions& o) { o.controller.balance.walking.k_icp = k; }});
    for (double b : {0.2, 0.3, 1.0})
      p.push_back({"toe_damping_" + number(b), [b](walk::WalkOptions& o) { o.plant.toe_damping = b; }});
    for (double k : {100.0, 150.0, 600.0})
      p.push_back({"toe_stiffness_" + number(k), [k](walk::WalkOptions& o) { o.plant.toe_stiffness = k; }});
    p.push_back({"knee_weight_1.9", [](walk::WalkOptions& o) { o.controller.knee.weight = 1.9; }});
    p.push_back({"swing_0.75", [](walk::WalkOptions& o) { o.gait.swing_time = 0.75; }});
    return p;
  }();
  return all;
}

class PerturbedWalk : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(PerturbedWalk, CompletesAtTheOneTickStep) {
  const auto& [model, index] = GetParam();
  walk::WalkOptions o;
  o.model = model;
  o.record_ticks = false;
  o.plant.implicit_stiffness = true;
  perturbations()[index].apply(o);
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_STREQ(walk::to_string(r.end), "completed")
      << model << ", " << perturbations()[index].name << ": " << r.message;
  EXPECT_LT(r.final_position_error(), 0.05) << "m from the planned final footholds";
}

INSTANTIATE_TEST_SUITE_P(Models, PerturbedWalk, ::testing::Combine(::testing::Values("toe"), ::testing::Range(0, 12)),
                         [](const auto& param_info) {
                           std::string n = std::get<0>(param_info.param) + "_" +
                                           perturbations()[std::get<1>(param_info.param)].name;
                           for (char& c : n)
                             if (c == '.') c = 'p';
                           return n;
                         });

}  // namespace
}  // namespace hallux
