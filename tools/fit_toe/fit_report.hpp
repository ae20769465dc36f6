#pragma once
// The fit's files: fit.txt (key: value lines) and profiles.csv (human,
// start, fitted and flat-foot profiles on the % stance grid).
#include <optional>
#include <string>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"
#include "fit/identifiability.hpp"

namespace hallux::fit_toe {

// `id`: identifiability(fit).  Throws std::runtime_error naming the file it cannot write.
void write_fit_report(const std::string& dir, const HumanReference& human, const FitResult& fit,
                      const std::optional<Identifiability>& id, const std::optional<Evaluated>& flat);

}  // namespace hallux::fit_toe
