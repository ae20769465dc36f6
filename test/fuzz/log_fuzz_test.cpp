// Mutated LCM logs (1000, deterministic seeds) through every log reader:
// hallux_run_log (hallux-log-summary, hallux-walk-report) and
// hallux-render's.  Corrupt headers (lengths past the end of the file, a
// data length of 0x7fffffff, a channel of length 0), cut files, garbage
// between events and damaged payloads must give problems, never a crash;
// the programs themselves exit 0 or 1 with a message, never by a signal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hallux/lcm_log/log_reader.hpp"
#ifdef HALLUX_HAVE_RENDER
#include "hallux/render/inputs.hpp"
#endif
#include "hallux/run_log/run_log.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "mutator.hpp"

namespace hallux {
namespace {

namespace fs = std::filesystem;
constexpr int kLogs = 1000;

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& p, const std::vector<uint8_t>& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<long>(b.size()));
}

struct Seed {
  fs::path dir = fs::temp_directory_path() / ("hallux-logfuzz-" + std::to_string(::getpid()));
  std::vector<uint8_t> bytes;
  std::vector<size_t> events;  // offsets of the event headers
  Seed() {
    fs::create_directories(dir);
    walk::WalkOptions o;
    o.duration = 0.03;
    o.record_ticks = false;
    o.log_path = (dir / "seed.lcmlog").string();
    walk::run_walk(o);
    bytes = read_bytes(o.log_path);
    for (size_t at = 0; at + 4 <= bytes.size(); ++at)
      if (bytes[at] == 0xED && bytes[at + 1] == 0xA1 && bytes[at + 2] == 0xDA && bytes[at + 3] == 0x01)
        events.push_back(at);
  }
  ~Seed() { fs::remove_all(dir); }
};

void put_be32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    if (at + i < b.size()) b[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

// One damaged log; `structural` when its event structure (not only a
// payload) was hit and the reader must say so (a cut exactly between two
// events leaves a clean, shorter log: not structural).
std::vector<uint8_t> damage(const Seed& seed, test::Mutator& m, bool& structural) {
  std::vector<uint8_t> b = seed.bytes;
  const size_t event = seed.events[m.below(seed.events.size())];
  structural = true;
  switch (m.below(5)) {
    case 0: {  // a lying length in one header (channel at +20, data at +24)
      static const uint32_t lies[] = {0x7fffffffu, 0xffffffffu, 0x80000000u, 0u, 1000u, 0x10000000u};
      put_be32(b, event + (m.chance(0.5) ? 24 : 20), lies[m.below(std::size(lies))]);
      break;
    }
    case 1:  // cut anywhere
      b.resize(m.below(b.size()));
      structural = std::find(seed.events.begin(), seed.events.end(), b.size()) == seed.events.end();
      break;
    case 2: {  // garbage between two events
      std::vector<uint8_t> junk(1 + m.below(300));
      for (uint8_t& x : junk) x = static_cast<uint8_t>(m.below(256));
      b.insert(b.begin() + static_cast<long>(event), junk.begin(), junk.end());
      break;
    }
    default:  // bytes anywhere: headers or payloads
      b = m.mutate(b);
      structural = false;
  }
  return b;
}

TEST(LogFuzz, ReadersReportCorruptLogsAndNeverCrash) {
  const Seed seed;
  ASSERT_GT(seed.events.size(), 50u);
  {
    const run_log::RunLog clean = run_log::read_run_log((seed.dir / "seed.lcmlog").string());
    ASSERT_GE(clean.states.size(), 29u);
    EXPECT_TRUE(clean.problems.empty());
  }
  test::Mutator m(21);
  const fs::path path = seed.dir / "mutant.lcmlog";
  int with_problems = 0, structural_count = 0;
  for (int i = 0; i < kLogs; ++i) {
    bool structural = false;
    write_bytes(path, damage(seed, m, structural));
    run_log::RunLog run;
    ASSERT_NO_THROW(run = run_log::read_run_log(path.string())) << "log " << i;
    if (structural) {
      ++structural_count;
      EXPECT_FALSE(run.problems.empty()) << "log " << i << ": a damaged event structure read as clean";
    }
    if (!run.problems.empty()) ++with_problems;
    for (const std::string& p : run.problems) EXPECT_EQ(p.rfind(path.string(), 0), 0u) << "names the file: " << p;
#ifdef HALLUX_HAVE_RENDER
    // hallux-render's reader, drawing nothing.
    render::RenderRunOptions so;
    so.out_dir = (seed.dir / "render").string();
    so.frames = false;
    std::ostringstream out;
    render::RenderRun render_run(so, out);
    try {
      render::run_log(path.string(), {}, render_run, out);
    } catch (const render::RenderError&) {  // e.g. no state left in the log: said, not crashed
    }
#endif
  }
  EXPECT_GT(structural_count, kLogs / 2);
  EXPECT_GT(with_problems, kLogs / 3);
}

// The programs on corrupt logs: exit 0 or 1, one message, no signal.
TEST(LogFuzz, LogSummaryExitsCleanlyOnCorruptLogs) {
  const Seed seed;
  test::Mutator m(22);
  const fs::path path = seed.dir / "mutant.lcmlog";
  for (int i = 0; i < 20; ++i) {
    std::vector<uint8_t> b = seed.bytes;
    put_be32(b, seed.events[m.below(seed.events.size())] + 24, i % 2 ? 0x7fffffffu : 0xffffffffu);
    write_bytes(path, b);
    const std::string cmd =
        std::string(HALLUX_BINARY_DIR) + "/bin/hallux-log-summary " + path.string() + " >/dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc)) << "hallux-log-summary died by a signal on log " << i;
    EXPECT_TRUE(WEXITSTATUS(rc) == 0 || WEXITSTATUS(rc) == 1) << WEXITSTATUS(rc);
  }
}

}  // namespace
}  // namespace hallux
