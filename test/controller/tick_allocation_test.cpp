// The controller's tick allocates no heap memory: the walk's states and plans
// are recorded in hallux-walk's loop, then replayed into a fresh controller
// with malloc counted around each WalkingController::update (no library
// exempt: the tick's dynamics are the controller's own).  The replay also
// shows the tick is a function of its inputs: its torques match the walk's
// to the last bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <vector>

#include "hallux/controller/walking_controller.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/test/alloc_counter.hpp"
#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

struct RecordedTick {
  controller::RobotStateInput state;
  std::optional<controller::WalkingCommand> plan;
  Eigen::VectorXd tau;
};

// Ticks of the first 4.5 s of the paper's walk: standing, the first steps,
// toe-off and touchdowns on both feet.
std::vector<RecordedTick> record_walk(const std::string& model) {
  walk::WalkOptions o;
  o.model = model;
  o.duration = 4.5;
  o.record_ticks = false;
  std::vector<RecordedTick> ticks;
  o.observers.push_back([&ticks](const walk::TickView& v) {
    RecordedTick t{v.state, std::nullopt, v.controller.output().tau};
    if (const controller::WalkingCommand* c = v.controller.walking_command()) t.plan = *c;
    ticks.push_back(std::move(t));
  });
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_EQ(r.end, walk::WalkEnd::Completed) << r.message;
  return ticks;
}

class TickAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(TickAllocation, WalkingTicksAllocateNothing) {
  const std::vector<RecordedTick> ticks = record_walk(GetParam());
  ASSERT_GT(ticks.size(), 4000u);
  const model::RobotModel robot = model::load_urdf(model::resolve_model(GetParam()));
  controller::WalkingController controller(robot, controller::ControllerParameters{});
  constexpr size_t kWarmUp = 2;  // the first solve sizes the QP solver's buffers
  long allocations = 0, allocating_ticks = 0, walking_ticks = 0, toe_off_ticks = 0;
  size_t first_allocating = 0;
  for (size_t i = 0; i < ticks.size(); ++i) {
    const RecordedTick& t = ticks[i];
    if (t.plan) controller.set_walking_command(*t.plan);
    long n = 0;
    {
      test::AllocationCounter counter;
      controller.update(t.state);
      n = counter.count();
    }
    ASSERT_TRUE(controller.output().tau.cwiseEqual(t.tau).all()) << "tick " << t.state.tick << " differs";
    if (i < kWarmUp) continue;
    if (n > 0 && allocating_ticks++ == 0) first_allocating = i;
    allocations += n;
    walking_ticks += controller.walking().walking;
    for (int s = 0; s < 2; ++s) toe_off_ticks += controller.walking().foot_mode[s] == controller::FootMode::ToeOff;
  }
  const double ticks_counted = static_cast<double>(ticks.size() - kWarmUp);
  std::printf("%s: %.2f allocations a tick\n", GetParam().c_str(), allocations / ticks_counted);
  EXPECT_GT(walking_ticks, 3000);
  EXPECT_GT(toe_off_ticks, 100);  // the walk reached the feet's every mode
  EXPECT_EQ(allocations, 0) << allocating_ticks << " ticks allocated, the first tick "
                            << (allocating_ticks > 0 ? ticks[first_allocating].state.tick : -1);
}

INSTANTIATE_TEST_SUITE_P(Models, TickAllocation, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
