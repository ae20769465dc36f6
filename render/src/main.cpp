// hallux-render: flags, signals, run.  Everything else is in the library.
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "hallux/render/app.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  using namespace hallux::render;
  AppOptions options;
  try {
    options = parse_args(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const RenderError& e) {
    std::cerr << "hallux-render: " << e.what() << "\n";
    return 1;  // bad input, like every other (the message names the flag)
  }
  if (options.help) {
    std::cout << help_text();
    return 0;
  }
  // First signal: finish the outputs and exit; the loops poll g_stop.
  struct sigaction sa = {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    return run_app(options, std::cerr, &g_stop);
  } catch (const std::exception& e) {
    std::cerr << "hallux-render: error: " << e.what() << "\n";
    return 1;
  }
}
