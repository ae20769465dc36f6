#include "hallux/render/video_pipe.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

extern char** environ;

namespace hallux::render {

std::string find_on_path(const std::string& program) {
  auto executable = [](const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (executable(candidate)) return candidate;
  }
  return "";
}

VideoPipe::VideoPipe(const std::string& path, int width, int height, double fps, const std::string& ffmpeg)
    : path_(path), width_(width), height_(height) {
  const std::string exe = find_on_path(ffmpeg);
  if (exe.empty()) throw RenderError("'" + ffmpeg + "' not found on PATH; install Debian's ffmpeg package for --video");
  // A write to a pipe whose reader died must become an error, not a signal.
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (::pipe(fds) != 0) throw RenderError(std::string("pipe() for ffmpeg failed: ") + std::strerror(errno));

  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // x264 with yuv420p needs even dimensions; pad by one pixel when odd.
  std::vector<std::string> args = {exe,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-framerate",
                                   rate,
                                   "-i",
                                   "pipe:0",
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   "veryfast",
                                   "-crf",
                                   "20",
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);  // own group: terminal SIGINT goes to us only
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw RenderError("cannot start " + exe + ": " + std::strerror(rc));
  }
  pid_ = pid;
  fd_ = fds[1];
}

VideoPipe::~VideoPipe() { finish(); }

void VideoPipe::write(const Image& frame) {
  if (fd_ < 0) throw RenderError("video '" + path_ + "' is already finished");
  if (frame.width != width_ || frame.height != height_)
    throw RenderError("video frame size changed; all frames must be " + std::to_string(width_) + "x" +
                      std::to_string(height_));
  const auto* p = reinterpret_cast<const char*>(frame.rgb.data());
  size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw RenderError("ffmpeg stopped taking frames for '" + path_ + "' (" + std::strerror(errno) +
                        "); its message is above");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  ++frames_;
}

bool VideoPipe::finish() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (pid_ < 0) return true;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace hallux::render
