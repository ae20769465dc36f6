#pragma once
#include <string>

namespace hallux::model {

// "flat" and "toe" name the committed Atlas v3 models; anything else is a
// path.  The model folder is $HALLUX_MODEL_DIR when set, else the source
// tree's plant/models.
std::string resolve_model(const std::string& name_or_path);

}  // namespace hallux::model
