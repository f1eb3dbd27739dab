#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/study/SimulationBackend.h"

namespace tmsarch::mpi {

// The study's simulations spread over MPI ranks (README, "Across machines
// with MPI"). Every rank computes the same study up to the simulations (the
// enumeration and verification are deterministic); then rank 0 hands out
// architecture indices one at a time to whichever rank asks, simulates on
// its own `localThreads` meanwhile, and stores every result as it arrives.
// Architectures differ in cost (some scenarios take several times longer),
// so handing them out on request keeps every rank busy to the end. Results
// travel as encodeArchitectureRuns bytes, exact to the bit, so results.json
// is the same for any number of ranks. Only the main thread calls MPI
// (MPI_THREAD_FUNNELED).
class MpiSimulationBackend : public SimulationBackend {
 public:
  MpiSimulationBackend(int rank, int size, int localThreads);
  void run(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
           const StoreArchitecture& store, const CancelFlag* cancel) override;

  // Collective start: rank 0 says whether the study goes ahead (its inputs
  // and folder checked out); the others learn it. Every rank calls it once.
  bool agreeToStart(bool ok);
  bool started() const { return agreed_; }
  // Rank 0, after the run: how many architectures each rank simulated.
  const std::vector<int>& simulatedPerRank() const { return perRank_; }

 private:
  void coordinate(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
                  const StoreArchitecture& store, const CancelFlag* cancel, std::string& stored);
  void share(std::string& stored, const StoreArchitecture& store);
  void serve(const SimulateArchitecture& simulate);

  int rank_;
  int size_;
  int localThreads_;
  bool agreed_ = false;
  std::vector<int> perRank_;
};

}  // namespace tmsarch::mpi
