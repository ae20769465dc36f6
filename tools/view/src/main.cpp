// hallux-view: one self-contained HTML page replaying walk logs in 3D, with
// overlays and linked plots.  Everything else is in the library.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "hallux/render/image.hpp"
#include "hallux/view/view_app.hpp"
#include "hallux/view/view_error.hpp"

int main(int argc, char** argv) {
  using namespace hallux::view;
  ViewOptions o;
  std::string toe, flat, meshes = "auto";
  std::vector<std::string> logs, models;
  CLI::App app{
      "hallux-view: writes one HTML file that replays hallux walk logs in 3D (three.js, the robot's meshes, "
      "GRF/CoP/ICP/CMP/footholds/knee-state overlays) with linked plots of knee angle, CoM height and GRF; it "
      "opens offline in any browser with WebGL"};
  app.add_option("--toe", toe, "LCM log of the toe-model walk (label 'toe')")->type_name("LOG");
  app.add_option("--flat", flat, "LCM log of the flat-foot walk (label 'flat')")->type_name("LOG");
  app.add_option("logs", logs, "further walks, LABEL=LOG or LOG (label: the file name)")->type_name("[LABEL=]LOG");
  app.add_option("--out", o.out, "the HTML file to write")->type_name("FILE")->required();
  app.add_option("--rate", o.track.rate_hz, "frames per simulated second in the page (exact logged states)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--model", models, "LABEL=URDF: the model of that walk, instead of looking it up by name")
      ->type_name("LABEL=URDF");
  app.add_option("--model-dir", o.model_dirs,
                 "directory searched for the URDF a log names (before $HALLUX_MODEL_PATH and plant/models)")
      ->type_name("DIR");
  app.add_option("--meshes", meshes, "auto (meshes where found, else URDF primitives), on (fail without), off")
      ->capture_default_str();
  app.add_option("--mesh-dir", o.mesh_dirs, "directory searched for meshes (before $HALLUX_MESH_PATH, dart-doc)")
      ->type_name("DIR");
  app.add_option("--three-dir", o.three_dir, "libjs-three's directory (three.min.js, examples/js/controls)")
      ->capture_default_str();
  app.add_option("--human-grf", o.human_grf,
                 "human GRF files (.mot/.csv, hallux_grf) whose mean +- SD the GRF plots show; default: the "
                 "built-in normal-walking curve")
      ->type_name("FILE");
  app.add_option("--contact-hold", o.track.contact_hold,
                 "s a contact change must last to count as heel strike / toe-off (as hallux-walk-report)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--title", o.title, "page title (default: hallux walks: LABEL vs LABEL)");
  app.footer(
      "At least one walk.  Open the file in a browser (file:// works; nothing is fetched).  Exit code 0 on "
      "success, 1 on bad input (one line naming it), 2 on bad flags.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is a ParseError too
  }
  try {
    o.meshes = hallux::render::parse_mesh_mode(meshes);
    if (!toe.empty()) o.runs.push_back({"toe", toe, "--toe"});
    if (!flat.empty()) o.runs.push_back({"flat", flat, "--flat"});
    for (const std::string& l : logs) o.runs.push_back(parse_run(l));
    for (const std::string& m : models) {
      const auto eq = m.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == m.size())
        throw ViewError("--model '" + m + "': write LABEL=URDF, e.g. --model toe=plant/models/atlas_v3_toe.urdf");
      o.models[m.substr(0, eq)] = m.substr(eq + 1);
    }
    write_view(o, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "hallux-view: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
