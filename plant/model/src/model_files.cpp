#include "hallux/model/model_files.hpp"

#include <cstdlib>

namespace hallux::model {

std::string resolve_model(const std::string& name_or_path) {
  const char* env = std::getenv("HALLUX_MODEL_DIR");
  const std::string dir = env ? env : HALLUX_MODEL_DIR;
  if (name_or_path == "flat") return dir + "/atlas_v3_flat.urdf";
  if (name_or_path == "toe") return dir + "/atlas_v3_toe.urdf";
  return name_or_path;
}

}  // namespace hallux::model
