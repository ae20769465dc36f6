#include "hallux/walk_report/model_run.hpp"

namespace hallux::walk_report {

ModelRun analyse_log(const std::string& label, const std::string& path, const MetricOptions& options,
                     const std::string& option) {
  run_log::RunLog log;
  try {
    log = run_log::read_run_log(path);
  } catch (const run_log::LogError& e) {
    throw InputError(option + ": " + e.what());
  }
  ModelRun run;
  run.label = label;
  run.log_problems = log.problems;
  run.series = make_series(log);
  run.metrics = compute_metrics(run.series, options);
  return run;
}

}  // namespace hallux::walk_report
