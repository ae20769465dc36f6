// The three processes on two hosts: two network namespaces joined by a veth
// pair, LCM at ttl=1 (two_hosts.sh), one process on the other host.  They
// end in the same state as the walk in one process, to the last bit; and so
// they do with 5 % of the datagrams lost at one receiver, the plant, the
// planner and the controller in turn (host B's firewall drops every 20th
// LCM datagram it receives).  The controller keeps plans by tick and waits
// for the one a state names; the plant sends a state again after 5 ms
// without an answer, and the planner its plans.
#include <gtest/gtest.h>

#include "hallux/walk/walk_runner.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

// Standing, the first transfer, the first step and its touchdown replanning.
constexpr double kSeconds = 3.0;

const std::string& reference() {
  static const std::string text = [] {
    const test::fs::path dir = test::scratch_dir("network-ref");
    walk::WalkOptions o;
    o.model = "toe";
    o.duration = kSeconds;
    o.record_ticks = false;
    o.final_state_path = (dir / "final.txt").string();
    const walk::WalkResult r = walk::run_walk(o);
    EXPECT_STREQ(walk::to_string(r.end), "completed") << r.message;
    const std::string t = test::read_text(dir / "final.txt");
    test::fs::remove_all(dir);
    return t;
  }();
  return text;
}

struct TwoHostRun {
  int rc = -1;
  std::string out, final_state, planner, controller;
  long dropped = 0;
};

TwoHostRun two_hosts(const std::string& remote, int loss_every) {
  const test::fs::path dir = test::scratch_dir("two-hosts-" + remote);
  const std::string cmd = std::string(HALLUX_SOURCE_DIR) + "/test/walk/two_hosts.sh " + HALLUX_BINARY_DIR + "/bin " +
                          dir.string() + " toe " + std::to_string(kSeconds) + " " + remote + " " +
                          std::to_string(loss_every) + " --fall-height 0.5 --resend-after 0.005";
  TwoHostRun r;
  std::tie(r.rc, r.out) = test::run_command(cmd);
  r.final_state = test::read_text(dir / "final.txt");
  r.planner = test::read_text(dir / "planner.txt");
  r.controller = test::read_text(dir / "controller.txt");
  const std::string dropped = test::read_text(dir / "dropped.txt");
  r.dropped = dropped.empty() ? 0 : std::stol(dropped);
  r.out += test::read_text(dir / "plant.txt");
  test::fs::remove_all(dir);
  return r;
}

TEST(TwoHosts, ControllerOnAnotherHostEndsInTheSameStateAsOneProcess) {
  const TwoHostRun r = two_hosts("controller", 0);
  ASSERT_EQ(r.rc, 0) << r.out << r.controller;
  ASSERT_FALSE(r.final_state.empty());
  EXPECT_EQ(r.final_state, reference()) << "two hosts and one process end in different states";
  EXPECT_NE(r.controller.find("the plant ended its run"), std::string::npos) << r.controller;
  EXPECT_NE(r.planner.find("the plant ended its run"), std::string::npos) << r.planner;
}

class LossAtOneReceiver : public ::testing::TestWithParam<std::string> {};

TEST_P(LossAtOneReceiver, FivePercentLostStillEndsInTheSameState) {
  const TwoHostRun r = two_hosts(GetParam(), 20);
  ASSERT_EQ(r.rc, 0) << r.out << r.controller << r.planner;
  EXPECT_GT(r.dropped, 300) << "the firewall dropped too little to test anything";
  EXPECT_EQ(r.final_state, reference()) << GetParam() << " lost " << r.dropped
                                        << " datagrams and the run ended elsewhere: " << r.controller << r.planner;
  std::printf("loss at the %s: %ld datagrams dropped; %s%s", GetParam().c_str(), r.dropped, r.planner.c_str(),
              r.controller.c_str());
}

INSTANTIATE_TEST_SUITE_P(Receivers, LossAtOneReceiver, ::testing::Values("plant", "planner", "controller"));

// Two runs at once on one bus (one network namespace, LCM's default URL):
// each process answers only its own run, so both end where a run alone
// does, and each plant reports the other.
TEST(OneBusTwoRuns, KeepApartAndReportEachOther) {
  constexpr double kShort = 2.0;
  const test::fs::path dir = test::scratch_dir("two-runs");
  walk::WalkOptions o;
  o.model = "flat";
  o.duration = kShort;
  o.record_ticks = false;
  o.final_state_path = (dir / "reference.txt").string();
  ASSERT_STREQ(walk::to_string(walk::run_walk(o).end), "completed");
  auto one = [&](const std::string& name) {
    return std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR +
           "/bin --model flat --duration " + std::to_string(kShort) +
           " --no-log --plant-args '--quiet --fall-height 0.5 --final-state " + (dir / (name + ".txt")).string() +
           "' plant planner controller > " + (dir / (name + ".out")).string() + " 2>&1";
  };
  const std::string both = one("a") + " & " + one("b") + "; wait";
  const auto [rc, out] =
      test::run_command(std::string(HALLUX_SOURCE_DIR) + "/tools/hallux-netns bash -c \"" + both + "\"");
  const std::string a = test::read_text(dir / "a.out"), b = test::read_text(dir / "b.out");
  const std::string reference = test::read_text(dir / "reference.txt");
  EXPECT_EQ(test::read_text(dir / "a.txt"), reference) << a;
  EXPECT_EQ(test::read_text(dir / "b.txt"), reference) << b;
  // Whichever started second hears the first at once; the first hears the second from its first state.
  EXPECT_NE((a + b).find("hallux-plant: another plant (run "), std::string::npos) << a << b;
  EXPECT_NE((a + b).find("ignored: this plant is run"), std::string::npos) << a << b;
  test::fs::remove_all(dir);
}

}  // namespace
}  // namespace hallux
