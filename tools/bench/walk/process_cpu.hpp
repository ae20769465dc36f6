#pragma once
// CPU time of a process's children, sampled from /proc while they run (the
// benchmark's view of the three processes under tools/hallux, which are the
// launcher's direct children: hallux-netns and unshare exec, they do not fork).

#include <sys/types.h>

#include <map>
#include <string>

namespace hallux::bench {

struct ChildCpu {
  std::string name;     // comm: the first 15 characters of the program name
  double cpu = 0.0;     // s, user + system, latest sample
  double at_mark = -1;  // s, the sample taken at mark(); -1 if the child appeared after it
};

class ChildCpuSampler {
 public:
  explicit ChildCpuSampler(pid_t parent) : parent_(parent) {}
  // One pass over /proc; call every few ms while the children run.
  void sample();
  // Remember every child's CPU time now (e.g. when the plant starts, so the
  // others' start-up is left out).
  void mark();
  const std::map<pid_t, ChildCpu>& children() const { return children_; }
  // Summed over the children called `name`: CPU since mark() (all of it for a
  // child that appeared later).
  double cpu_since_mark(const std::string& name) const;
  bool has(const std::string& name) const;

 private:
  pid_t parent_;
  std::map<pid_t, ChildCpu> children_;
};

}  // namespace hallux::bench
