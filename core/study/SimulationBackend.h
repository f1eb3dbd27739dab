#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/model/Progress.h"
#include "core/sim/ScenarioResult.h"

namespace tmsarch {

// Simulates every scenario of architecture `index` (of the study's list) in
// the calling process and returns the results in scenario order. Thread-safe.
using SimulateArchitecture = std::function<std::vector<ScenarioResult>(std::size_t index)>;
// Files the results of architecture `index` into the study; never called
// concurrently with itself.
using StoreArchitecture = std::function<void(std::size_t index, std::vector<ScenarioResult>&& runs)>;

// Where the study's simulations run. The study hands over the architectures
// to simulate; a backend decides which process and thread simulates which,
// and stores every result exactly once. The study's result is the same for
// every backend, since results go to per-architecture slots. The local one
// uses threads; a distributed one (tmsarch-mpi) spreads them over processes
// without the study knowing how.
class SimulationBackend {
 public:
  virtual ~SimulationBackend() = default;
  // Stops handing out work once `cancel` is set.
  virtual void run(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
                   const StoreArchitecture& store, const CancelFlag* cancel) = 0;
};

// Threads of this process, each taking the next architecture when it is free.
class LocalSimulationBackend : public SimulationBackend {
 public:
  explicit LocalSimulationBackend(int threads) : threads_(threads) {}
  void run(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
           const StoreArchitecture& store, const CancelFlag* cancel) override;

 private:
  int threads_;
};

}  // namespace tmsarch
