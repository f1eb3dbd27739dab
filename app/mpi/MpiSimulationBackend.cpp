#include "app/mpi/MpiSimulationBackend.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/study/ScenarioResultCodec.h"

namespace tmsarch::mpi {
namespace {

constexpr int kTagResult = 1;  // worker -> 0: index + results (empty: ready for the first)
constexpr int kTagWork = 2;    // 0 -> worker: index to simulate, -1: no more

std::string resultMessage(std::size_t index, const std::vector<ScenarioResult>& runs) {
  const auto i = static_cast<std::int64_t>(index);
  std::string message(reinterpret_cast<const char*>(&i), sizeof i);
  message += encodeArchitectureRuns({}, runs);
  return message;
}

// The runs without their series, which only rank 0 writes: what the other
// ranks are told, so that each holds the whole study after every pass.
std::string metricsMessage(std::size_t index, std::vector<ScenarioResult> runs) {
  for (ScenarioResult& r : runs) r.series = {};
  std::string message = resultMessage(index, runs);
  const auto length = static_cast<std::uint64_t>(message.size());
  return std::string(reinterpret_cast<const char*>(&length), sizeof length) + message;
}

}  // namespace

MpiSimulationBackend::MpiSimulationBackend(int rank, int size, int localThreads)
    : rank_(rank), size_(size), localThreads_(localThreads < 1 ? 1 : localThreads) {}

bool MpiSimulationBackend::agreeToStart(bool ok) {
  int go = ok ? 1 : 0;
  MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  agreed_ = true;
  return go == 1;
}

void MpiSimulationBackend::run(const std::vector<std::size_t>& architectures, const SimulateArchitecture& simulate,
                               const StoreArchitecture& store, const CancelFlag* cancel) {
  std::string stored;  // rank 0: every result of this pass, metrics only
  if (rank_ == 0)
    coordinate(architectures, simulate, store, cancel, stored);
  else
    serve(simulate);
  share(stored, store);
  // A study may run several passes (a screened one: the screen, then the
  // full suite for the kept). No rank starts asking for the next pass's work
  // before every rank has finished this one, or rank 0 would take a worker's
  // request for the next pass as one for this pass.
  MPI_Barrier(MPI_COMM_WORLD);
}

// Every rank files every result of the pass, in rank 0's order: a later
// stage that derives its work from earlier results (the tuning stage's
// candidates and references, docs/method.md#tuning) then computes the same
// on every rank.
void MpiSimulationBackend::share(std::string& stored, const StoreArchitecture& store) {
  std::uint64_t bytes = stored.size();
  MPI_Bcast(&bytes, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  stored.resize(static_cast<std::size_t>(bytes));
  // In pieces below MPI's int count.
  constexpr std::uint64_t kPiece = 1u << 30;
  for (std::uint64_t at = 0; at < bytes; at += kPiece)
    MPI_Bcast(stored.data() + at, static_cast<int>(std::min(kPiece, bytes - at)), MPI_BYTE, 0, MPI_COMM_WORLD);
  if (rank_ == 0) return;
  for (std::size_t at = 0; at + sizeof(std::uint64_t) <= stored.size();) {
    std::uint64_t length = 0;
    std::memcpy(&length, stored.data() + at, sizeof length);
    at += sizeof length;
    if (length > stored.size() - at || length < sizeof(std::int64_t))
      throw std::runtime_error("tmsarch-mpi: the shared results are cut short");
    std::int64_t index = 0;
    std::memcpy(&index, stored.data() + at, sizeof index);
    DecodedArchitectureRuns decoded = decodeArchitectureRuns(
        std::string_view(stored).substr(at + sizeof index, static_cast<std::size_t>(length) - sizeof index));
    store(static_cast<std::size_t>(index), std::move(decoded.runs));
    at += static_cast<std::size_t>(length);
  }
}

void MpiSimulationBackend::coordinate(const std::vector<std::size_t>& architectures,
                                      const SimulateArchitecture& simulate, const StoreArchitecture& store,
                                      const CancelFlag* cancel, std::string& stored) {
  std::mutex handing, storing;
  std::size_t next = 0;
  perRank_.assign(static_cast<std::size_t>(size_), 0);
  auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(handing);
    if (next >= architectures.size() || cancelled(cancel)) return std::nullopt;
    return architectures[next++];
  };
  // Rank 0's own simulation threads take from the same queue.
  std::vector<std::thread> local;
  for (int t = 0; t < localThreads_; ++t)
    local.emplace_back([&] {
      while (auto index = take()) {
        std::vector<ScenarioResult> runs = simulate(*index);
        std::lock_guard lock(storing);
        stored += metricsMessage(*index, runs);
        store(*index, std::move(runs));
        ++perRank_[0];
      }
    });
  // Every other rank asks until told there is no more; polling with a
  // short sleep keeps this thread off the cores the simulations use.
  int active = size_ - 1;
  std::string buffer;
  while (active > 0) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    buffer.resize(static_cast<std::size_t>(bytes));
    MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (bytes > 0) {
      if (static_cast<std::size_t>(bytes) < sizeof(std::int64_t))
        throw std::runtime_error("tmsarch-mpi: a result message from rank " + std::to_string(status.MPI_SOURCE) +
                                 " is cut short");
      std::int64_t index = 0;
      std::memcpy(&index, buffer.data(), sizeof index);
      DecodedArchitectureRuns decoded = decodeArchitectureRuns(std::string_view(buffer).substr(sizeof(std::int64_t)));
      std::lock_guard lock(storing);
      stored += metricsMessage(static_cast<std::size_t>(index), decoded.runs);
      store(static_cast<std::size_t>(index), std::move(decoded.runs));
      ++perRank_[static_cast<std::size_t>(status.MPI_SOURCE)];
    }
    const std::optional<std::size_t> work = take();
    const std::int64_t reply = work ? static_cast<std::int64_t>(*work) : -1;
    MPI_Send(&reply, 1, MPI_INT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (!work) --active;
  }
  for (std::thread& t : local) t.join();
}

void MpiSimulationBackend::serve(const SimulateArchitecture& simulate) {
  std::string message;  // empty: ready for the first architecture
  for (;;) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
    std::int64_t index = -1;
    MPI_Recv(&index, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    message = resultMessage(static_cast<std::size_t>(index), simulate(static_cast<std::size_t>(index)));
  }
}

}  // namespace tmsarch::mpi
