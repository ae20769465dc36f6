#include "process_cpu.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hallux::bench {

void ChildCpuSampler::sample() {
  static const double tick = static_cast<double>(::sysconf(_SC_CLK_TCK));
  DIR* proc = ::opendir("/proc");
  if (!proc) return;
  while (const dirent* e = ::readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream in("/proc/" + std::string(e->d_name) + "/stat");
    std::string line;
    if (!std::getline(in, line)) continue;
    // pid (comm) state ppid ... field 14 utime, 15 stime; comm may hold spaces
    const size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent_) continue;
    std::string skip;
    for (int field = 5; field <= 13; ++field) rest >> skip;
    unsigned long long utime = 0, stime = 0;
    rest >> utime >> stime;
    ChildCpu& c = children_[pid];
    c.name = line.substr(open + 1, close - open - 1);
    c.cpu = (utime + stime) / tick;
  }
  ::closedir(proc);
}

void ChildCpuSampler::mark() {
  sample();
  for (auto& [pid, c] : children_) c.at_mark = c.cpu;
}

namespace {
// The kernel keeps 15 characters of a program's name ("hallux-controll").
bool same_program(const std::string& comm, const std::string& name) { return comm == name.substr(0, 15); }
}  // namespace

double ChildCpuSampler::cpu_since_mark(const std::string& name) const {
  double sum = 0.0;
  for (const auto& [pid, c] : children_)
    if (same_program(c.name, name)) sum += c.cpu - (c.at_mark >= 0 ? c.at_mark : 0.0);
  return sum;
}

bool ChildCpuSampler::has(const std::string& name) const {
  for (const auto& [pid, c] : children_)
    if (same_program(c.name, name)) return true;
  return false;
}

}  // namespace hallux::bench
