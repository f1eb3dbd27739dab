#include "app/cli/UncertaintyOptions.h"

#include <limits>

#include "core/model/ProjectSchema.h"

namespace tmsarch::cli {

void declareUncertaintyOptions(CommandLine& cl) {
  cl.option("--uncertainty", "N",
            "robust front: re-simulate the objective's scenarios of the candidates with N samples of the uncertain "
            "parameters (the project's spreads) and report each architecture's probability of being on the front "
            "(0 = none; default: the project's uncertainty settings)");
  cl.option("--uncertainty-seed", "S", "seed of the parameter samples (default: the project's uncertainty settings)");
}

bool readUncertaintyOptions(const CommandLine& cl, std::ostream& err, UncertaintyOverrides* overrides) {
  if (cl.has("--uncertainty")) {
    auto v = cl.integer("--uncertainty", 0, schema::kMaxUncertaintySamples, err);
    if (!v) return false;
    overrides->samples = static_cast<int>(*v);
  }
  if (cl.has("--uncertainty-seed")) {
    auto v = cl.integer("--uncertainty-seed", 0, std::numeric_limits<long long>::max(), err);
    if (!v) return false;
    overrides->seed = static_cast<std::uint64_t>(*v);
  }
  return true;
}

}  // namespace tmsarch::cli
