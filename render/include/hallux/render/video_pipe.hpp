#pragma once
// An MP4 written by an ffmpeg child fed raw RGB frames through a pipe.  The
// child runs in its own process group so a Ctrl-C aimed at hallux-render does
// not kill the encoder before the last frames and the trailer are written.

#include <string>

#include "hallux/render/image.hpp"

namespace hallux::render {

// Full path of an executable found on $PATH, or "" when there is none.
std::string find_on_path(const std::string& program);

class VideoPipe {
 public:
  // Starts `ffmpeg` (found on PATH unless `ffmpeg` is a path) writing
  // `path`; throws RenderError if it cannot be started.
  VideoPipe(const std::string& path, int width, int height, double fps, const std::string& ffmpeg = "ffmpeg");
  ~VideoPipe();  // finish()es
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  // Throws RenderError if ffmpeg has gone away (its own message is on stderr).
  void write(const Image& frame);
  // Closes the pipe and waits for ffmpeg; true when it exited cleanly.
  bool finish();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int width_, height_;
  int fd_ = -1;
  int pid_ = -1;
  int frames_ = 0;
};

}  // namespace hallux::render
