#include <mpi.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/Commands.h"
#include "app/cli/StudyCommandHooks.h"
#include "app/mpi/MpiSimulationBackend.h"

// tmsarch-mpi [study options]: `tmsarch-cli study` with the simulations
// spread over the MPI ranks (README, "Across machines with MPI"). Rank 0
// checks the inputs, owns the output folder and writes every file; the
// other ranks compute the same study up to the simulations and simulate what
// rank 0 hands them. The files are those of a single-process run.
int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "study") args.erase(args.begin());

  // One simulation thread per rank unless --threads says otherwise: start
  // one rank per core.
  tmsarch::mpi::MpiSimulationBackend backend(rank, size, 1);
  tmsarch::cli::StudyCommandHooks hooks;
  hooks.simulation = &backend;
  hooks.writeOutputs = rank == 0;
  hooks.defaultThreads = 1;
  hooks.beforeStudy = [&] { return backend.agreeToStart(true); };

  int code = 0;
  std::ostringstream quietOut, quietErr;
  const bool wantsHelp = !args.empty() && (args.front() == "--help" || args.front() == "-h");
  if (rank == 0) {
    code = tmsarch::cli::studyCommandWith(args, std::cout, std::cerr, hooks);
    if (!backend.simulatedPerRank().empty()) {
      std::cerr << "tmsarch-mpi: " << size << " ranks; architectures simulated by rank:";
      for (int n : backend.simulatedPerRank()) std::cerr << " " << n;
      std::cerr << "\n";
    }
  } else if (!wantsHelp) {
    code = tmsarch::cli::studyCommandWith(args, quietOut, quietErr, hooks);
  }
  // A rank that stopped before the start (bad input, a locked folder) still
  // takes part in the start, so that no rank waits for it.
  if (!backend.started() && !wantsHelp) backend.agreeToStart(false);
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return rank == 0 ? code : 0;
}
