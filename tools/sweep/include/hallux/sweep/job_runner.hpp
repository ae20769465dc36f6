#pragma once
// Runs programs as child processes, at most `parallel` at a time, each with
// the runner's stdout and stderr; reports each as it ends.  A stop request
// (e.g. from a signal handler) sends SIGTERM to the running children, waits
// for them, and starts no more.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace hallux::sweep {

struct Job {
  std::vector<std::string> argv;  // argv[0]: the program's path
};

// on_end(job index, exit status (128 + signal when killed, 127 when it
// could not start), wall seconds).  Returns the number of jobs that exited 0.
int run_jobs(const std::vector<Job>& jobs, int parallel, const std::function<void(size_t, int, double)>& on_end,
             const std::atomic<bool>* stop = nullptr);

}  // namespace hallux::sweep
