#pragma once
// hallux-render's command line and top-level run, kept out of main() so the
// tests can drive the program exactly as a user does.

#include <csignal>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "hallux/render/inputs.hpp"
#include "hallux/render/render_run.hpp"

namespace hallux::render {

struct AppOptions {
  RenderRunOptions render_run;
  Channels channels;
  std::string log_file;  // empty: live
  LiveOptions live;
  bool help = false;
};

// Throws RenderError with a message naming the flag and what it takes.
AppOptions parse_args(const std::vector<std::string>& args);
std::string help_text();

// Runs and returns the exit status (0 ok, 1 failure); messages go to `log`.
int run_app(const AppOptions& options, std::ostream& log, const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace hallux::render
