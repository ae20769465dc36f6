// The identifiability verdict from a fit's scan rows, on hand-made costs.
#include <gtest/gtest.h>

#include "fit/identifiability.hpp"

namespace hallux::fit_toe {
namespace {

Evaluated row(double k, double cost, bool walked = true) {
  Evaluated e;
  e.sim.spring.stiffness = k;
  e.sim.walked = walked;
  e.cost = cost;
  return e;
}

FitResult fit_with(std::vector<Evaluated> scan, double fitted_k, double fitted_cost) {
  FitResult f;
  f.scan = std::move(scan);
  f.fitted.stiffness = fitted_k;
  f.at_fitted = row(fitted_k, fitted_cost);
  return f;
}

TEST(Identifiability, AnInteriorMinimumWellBelowBothBoundsPinsK) {
  const auto id = identifiability(fit_with({row(30, 0.02), row(300, 0.011), row(3000, 0.014)}, 200, 0.01));
  ASSERT_TRUE(id.has_value());
  EXPECT_DOUBLE_EQ(id->lower_k, 30);
  EXPECT_DOUBLE_EQ(id->upper_k, 3000);
  EXPECT_NEAR(id->lower_ratio, 2.0, 1e-12);
  EXPECT_NEAR(id->upper_ratio, 1.4, 1e-12);
  EXPECT_TRUE(id->identified);
}

TEST(Identifiability, AFitOnABoundOrAShallowCurveDoesNot) {
  // The minimum at the stiff bound (the bound's ratio is 1).
  EXPECT_FALSE(
      identifiability(fit_with({row(30, 0.0129), row(300, 0.0117), row(3000, 0.00975)}, 3000, 0.00975))->identified);
  // Interior, but one bound only 1.2x the fit.
  EXPECT_FALSE(identifiability(fit_with({row(30, 0.03), row(300, 0.011), row(3000, 0.012)}, 300, 0.01))->identified);
}

TEST(Identifiability, FallenWalksDoNotCountAsBounds) {
  const auto id =
      identifiability(fit_with({row(30, 1.0, false), row(60, 0.02), row(300, 0.01), row(3000, 0.02)}, 300, 0.01));
  ASSERT_TRUE(id.has_value());
  EXPECT_DOUBLE_EQ(id->lower_k, 60);
  EXPECT_FALSE(identifiability(fit_with({row(30, 0.02), row(3000, 1.0, false)}, 30, 0.02)).has_value());
  EXPECT_FALSE(identifiability(fit_with({}, 60, 0.01)).has_value());
}

}  // namespace
}  // namespace hallux::fit_toe
