// hallux-walk-report: the paper's comparison (Figs. 4-6 and a table) from the
// LCM logs of a toe-model and a flat-foot walk.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "hallux/cli/number_checks.hpp"
#include "hallux/walk_report/walk_report.hpp"

int main(int argc, char** argv) {
  using namespace hallux::walk_report;
  ReportOptions o;
  CLI::App app{
      "hallux-walk-report: per-tick CSVs, Figs. 4-6 (PNG, gnuplot) and a toe vs flat-foot table "
      "(report.md, report.csv) from the LCM logs of hallux walks"};
  app.add_option("--toe", o.toe_log, "LCM log of the toe-model walk")->type_name("LOG");
  app.add_option("--flat", o.flat_log, "LCM log of the flat-foot walk")->type_name("LOG");
  std::vector<std::string> extra;
  app.add_option("--extra", extra,
                 "LABEL=LOG: one more walk as a table column (not in the figures), e.g. the toe model at another "
                 "toe stiffness; repeatable")
      ->type_name("LABEL=LOG");
  app.add_option("--out", o.out_dir, "output directory (created if missing)")->type_name("DIR")->required();
  app.add_option("--contact-hold", o.metrics.contact_hold,
                 "s a contact change must last to count as heel strike / toe-off (shorter is chatter)")
      ->capture_default_str()
      ->check(hallux::cli::InRange(0.0, 1.0));
  app.add_option("--toe-off-fraction", o.metrics.toe_off_fraction,
                 "last part of each left stance searched for the toe-off GRF peak")
      ->capture_default_str()
      ->check(hallux::cli::InRange(0.01, 1.0));
  app.add_option("--body-mass", o.metrics.stance.body_mass_kg,
                 "kg, for forces in body weights (default: from the ground force of the standing start)")
      ->check(hallux::cli::InRange(1.0, 1000.0));
  app.add_flag(
      "--no-plots", [&](std::int64_t) { o.plots = false; }, "write the CSVs and the table only");
  app.footer("At least one of --toe and --flat.  Exit code 0 on success, 1 on bad input (the message names it).");
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    for (const std::string& e : extra) o.extra.push_back(parse_extra_run(e));
    make_walk_report(o, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "hallux-walk-report: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
