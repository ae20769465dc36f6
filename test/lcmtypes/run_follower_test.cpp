// RunFollower: a peer latches onto the first plant it hears (or the run it
// was given), ignores other runs and reports each once, and notes its
// plant's end.
#include <gtest/gtest.h>

#include <vector>

#include "hallux/make_status.hpp"
#include "hallux/run_follower.hpp"

namespace hallux {
namespace {

TEST(RunFollower, LatchesOntoTheFirstPlantAndIgnoresOthers) {
  RunFollower run;
  std::vector<int64_t> reported;
  run.on_foreign = [&](int64_t other) { reported.push_back(other); };
  EXPECT_FALSE(run.heard_plant());
  EXPECT_FALSE(run.accept(9)) << "nothing before the first state";
  EXPECT_TRUE(run.accept_state(9));
  EXPECT_EQ(run.run_id(), 9);
  EXPECT_TRUE(run.heard_plant());
  EXPECT_FALSE(run.accept_state(4));
  EXPECT_FALSE(run.accept(4));
  EXPECT_FALSE(run.accept_state(4));
  EXPECT_TRUE(run.accept(9));
  EXPECT_FALSE(run.accept(0));
  EXPECT_TRUE(run.accept(0, true)) << "a client's message for every run";
  EXPECT_EQ(reported, std::vector<int64_t>{4}) << "each other run once";
}

TEST(RunFollower, AGivenRunIsTheOnlyOne) {
  RunFollower run(5);
  EXPECT_FALSE(run.accept_state(6));
  EXPECT_TRUE(run.accept_state(5));
  EXPECT_EQ(run.run_id(), 5);
}

TEST(RunFollower, EndsOnlyOnItsOwnPlantsEnd) {
  RunFollower run(5);
  run.on_status(make_status(6, 1, 1, "hallux-plant", status_t::OK, "end", "finished"));
  EXPECT_FALSE(run.plant_ended());
  run.on_status(make_status(5, 1, 1, "hallux-controller", status_t::OK, "end", "x"));
  EXPECT_FALSE(run.plant_ended());
  run.on_status(make_status(5, 1, 1, "hallux-plant", status_t::OK, "end", "finished"));
  EXPECT_TRUE(run.plant_ended());
}

}  // namespace
}  // namespace hallux
