#include "hallux/sweep/job_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <map>
#include <thread>

namespace hallux::sweep {
namespace {
using Clock = std::chrono::steady_clock;
}

int run_jobs(const std::vector<Job>& jobs, int parallel, const std::function<void(size_t, int, double)>& on_end,
             const std::atomic<bool>* stop) {
  struct Running {
    size_t job;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  size_t next = 0;
  int ok = 0;
  bool stopping = false;
  while (next < jobs.size() || !running.empty()) {
    if (stop && *stop && !stopping) {
      stopping = true;
      for (const auto& [pid, r] : running) kill(pid, SIGTERM);
    }
    while (!stopping && next < jobs.size() && static_cast<int>(running.size()) < std::max(1, parallel)) {
      const std::vector<std::string>& args = jobs[next].argv;
      std::vector<char*> argv;
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      const pid_t pid = fork();
      if (pid == 0) {
        execv(argv[0], argv.data());
        _exit(127);  // could not start: the parent reports the status
      }
      if (pid < 0) {
        on_end(next++, 127, 0.0);
        continue;
      }
      running[pid] = {next++, Clock::now()};
    }
    if (running.empty()) break;
    int status = 0;
    // Wake up now and then to notice a stop request.
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    if (code == 0) ++ok;
    on_end(it->second.job, code, std::chrono::duration<double>(Clock::now() - it->second.start).count());
    running.erase(it);
  }
  return ok;
}

}  // namespace hallux::sweep
