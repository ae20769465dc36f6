// The fit on measured human GRF (docs/human-grf.md, HALLUX_HUMAN_GRF_DIR):
// every file is read into the reference (with the body mass documented for
// it, not a guess), and a short fit ends below the cost it started from.
// Nothing here depends on the value found.  Skips without the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"
#include "hallux/test/human_grf_files.hpp"

namespace fs = std::filesystem;

namespace hallux::fit_toe {
namespace {

std::vector<std::string> mot_files() {
  std::vector<std::string> out;
  for (const fs::path& f : test::human_grf_files()) out.push_back(f.string());
  return out;
}

#define SKIP_WITHOUT_SHARED() HALLUX_SKIP_WITHOUT_HUMAN_GRF()

TEST(FitHumanData, EveryFileGoesIntoTheReferenceWithItsDocumentedMass) {
  SKIP_WITHOUT_SHARED();
  const std::vector<std::string> files = mot_files();
  ASSERT_GE(files.size(), 19u);
  std::size_t stances = 0;
  for (const std::string& f : files) {
    const grf::GrfTrial t = grf::load_grf(f, {});
    EXPECT_NE(t.mass_source, "option") << f;
    EXPECT_GT(t.body_mass_kg, 40.0) << f;  // the per-file values are checked in grf_human_files_test
    EXPECT_LT(t.body_mass_kg, 120.0) << f;
    EXPECT_FALSE(t.stances.empty()) << f;
    stances += t.stances.size();
  }
  const HumanReference h = load_human_reference(files, {});
  EXPECT_EQ(h.profile.n_stances, stances);
  EXPECT_EQ(h.profile.percent.size(), 101u);
}

TEST(FitHumanData, ShortFitLowersTheCostFromItsStart) {
  SKIP_WITHOUT_SHARED();
  walk::WalkOptions w;
  w.gait.steps = 3;
  Evaluator ev(make_simulation_setup(w, 0, {}), load_human_reference(mot_files(), {}).profile, {}, 0);
  FitOptions o;
  o.start = {60.0, 0.5};
  o.scan = 2;  // the bracket's ends, 30 and 3000 N m/rad
  o.max_iterations = 2;
  const FitResult r = fit_toe_spring(ev, o, nullptr);
  EXPECT_TRUE(r.at_start.sim.walked) << r.at_start.sim.message;
  EXPECT_LT(r.at_fitted.cost, r.at_start.cost);
  EXPECT_GE(r.fitted.stiffness, o.stiffness_min * (1 - 1e-9));
  EXPECT_LE(r.fitted.stiffness, o.stiffness_max * (1 + 1e-9));
  EXPECT_FALSE(r.iterations.empty());
}

}  // namespace
}  // namespace hallux::fit_toe
