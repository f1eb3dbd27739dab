#include <mutex>

#include "core/study/ParallelFor.h"
#include "core/study/SimulationBackend.h"

namespace tmsarch {

void LocalSimulationBackend::run(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
                                 const StoreArchitecture& store, const CancelFlag* cancel) {
  std::mutex storing;
  parallelFor(
      architectures.size(), threads_,
      [&](std::size_t i) {
        std::vector<ScenarioResult> runs = simulate(architectures[i]);
        std::lock_guard lock(storing);
        store(architectures[i], std::move(runs));
      },
      cancel);
}

}  // namespace tmsarch
