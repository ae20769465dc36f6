// Heel strikes, toe-offs, stances, knee transitions and the walking window
// found in a synthetic walk whose contact sequence is known (with chatter).
#include <gtest/gtest.h>

#include "hallux/walk_report/gait_events.hpp"
#include "test_support.hpp"

using namespace hallux::walk_report;
using namespace hallux::walk_report::test;

namespace {

constexpr double kTick = 1.5e-3;  // boundaries fall on a tick either side

void expect_events(const std::vector<ContactEvent>& got, const std::vector<std::pair<ContactEdge, double>>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].edge, want[i].first) << "event " << i;
    EXPECT_NEAR(got[i].t, want[i].second, kTick) << "event " << i;
  }
}

}  // namespace

TEST(WalkEvents, HeelStrikeAndToeOffOfBothFeetDespiteChatter) {
  const ModelRun run = analyse_synthetic("events", SyntheticWalk{});
  // Left: the first sample's "no contact" is not an event; the 3 ms bounce
  // at the first touchdown gives one heel strike dated at the first touch;
  // the 2 ms blip before the second lift-off dates it at the first lift.
  expect_events(contact_events(run.series, 0, 0.010), {{ContactEdge::ToeOff, kSwing1},
                                                       {ContactEdge::HeelStrike, kLand1},
                                                       {ContactEdge::ToeOff, kSwing3 - 0.004},
                                                       {ContactEdge::HeelStrike, kLand3}});
  expect_events(contact_events(run.series, 1, 0.010),
                {{ContactEdge::ToeOff, kSwing2}, {ContactEdge::HeelStrike, kLand2}});
}

TEST(WalkEvents, ToeLinkContactKeepsTheFootDown) {
  // During heel rise only the toe link touches: still stance, so the toe-off
  // is at the end of toe contact, not at heel rise.
  const ModelRun run = analyse_synthetic("heel_rise", SyntheticWalk{});
  const std::size_t i = static_cast<std::size_t>((kHeelRise + 0.05) * 1000.0);
  ASSERT_FALSE(run.series.samples[i].foot_contact[0]);
  ASSERT_TRUE(run.series.samples[i].toe_contact[0]);
  for (const ContactEvent& e : contact_events(run.series, 0, 0.010))
    EXPECT_FALSE(e.t > kHeelRise - kTick && e.t < kSwing3 - 0.005) << "event at heel rise, t=" << e.t;
}

TEST(WalkEvents, WithoutTheFilterChatterGivesExtraEdges) {
  const ModelRun run = analyse_synthetic("no_filter", SyntheticWalk{});
  // 2 left touchdowns + 1 bounce, 2 lift-offs + 1 blip, and tick 0.
  EXPECT_EQ(contact_events(run.series, 0, 0.0).size(), 4u + 4u + 1u);
}

TEST(WalkEvents, CompleteStancesRunFromHeelStrikeToToeOff) {
  const ModelRun run = analyse_synthetic("stances", SyntheticWalk{});
  const std::vector<Interval> st = complete_stances(contact_events(run.series, 0, 0.010));
  ASSERT_EQ(st.size(), 1u);  // the first stance has no heel strike, the last no toe-off
  EXPECT_NEAR(run.series.samples[st[0].begin].t, kLand1, kTick);
  EXPECT_NEAR(run.series.samples[st[0].end].t, kSwing3 - 0.004, kTick);
}

TEST(WalkEvents, KneeStateTransitionsOfTheLeftLeg) {
  const ModelRun run = analyse_synthetic("knee", SyntheticWalk{});
  const std::vector<KneeTransition> tr = knee_transitions(run.series, 0);
  const std::vector<std::tuple<double, int, int>> want = {{0.50, -1, 3}, {0.78, 3, 1}, {1.20, 1, 0},
                                                          {1.34, 0, 1},  {1.80, 1, 2}, {2.40, 2, 3},
                                                          {2.68, 3, 1},  {3.10, 1, 0}, {3.24, 0, 1}};
  ASSERT_EQ(tr.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(tr[i].t, std::get<0>(want[i]), kTick) << i;
    EXPECT_EQ(tr[i].from, std::get<1>(want[i])) << i;
    EXPECT_EQ(tr[i].to, std::get<2>(want[i])) << i;
  }
  EXPECT_TRUE(knee_transitions(run.series, 1).empty());  // the right leg stays at -1
  EXPECT_STREQ(knee_state_name(3), "Bent");
  EXPECT_STREQ(knee_state_name(-1), "none");
}

TEST(WalkEvents, WalkingWindowFromThePlan) {
  const ModelRun run = analyse_synthetic("window", SyntheticWalk{});
  const WalkingWindow w = walking_window(run.series);
  ASSERT_TRUE(w.from_plan);
  EXPECT_FALSE(w.ends_in_swing);
  EXPECT_NEAR(run.series.samples[w.samples.begin].t, kSwing1, kTick);
  EXPECT_NEAR(run.series.samples[w.samples.end - 1].t, kLand3, kTick);

  SyntheticWalk fell;
  fell.fall_at = 2.0;  // during the right swing
  const ModelRun f = analyse_synthetic("window_fell", fell);
  const WalkingWindow wf = walking_window(f.series);
  EXPECT_TRUE(wf.ends_in_swing);
  ASSERT_TRUE(wf.has_touchdown);
  EXPECT_NEAR(f.series.samples[wf.last_touchdown].t, kLand1, kTick);
}

TEST(WalkEvents, ReSentStatesAreReadOnce) {
  const ModelRun run = analyse_synthetic("dedupe", SyntheticWalk{});
  ASSERT_EQ(run.series.samples.size(), 4000u);
  for (std::size_t i = 0; i < run.series.samples.size(); ++i)
    ASSERT_EQ(run.series.samples[i].tick, static_cast<long long>(i));
  EXPECT_NEAR(run.series.samples[1000].com[0], com_x(1.0), 1e-12);  // the first copy, not the re-sent one
  EXPECT_EQ(run.series.commands_matched, 4000);
  EXPECT_EQ(run.series.plans_matched, 4000);
}
