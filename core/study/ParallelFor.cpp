#include "core/study/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace tmsarch {

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& task,
                 const CancelFlag* cancel) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    while (!cancelled(cancel)) {
      std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      task(i);
    }
  };
  const std::size_t extra =
      std::min<std::size_t>(count, static_cast<std::size_t>(std::max(threads, 1))) - (count ? 1 : 0);
  std::vector<std::thread> pool;
  pool.reserve(extra);
  for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace tmsarch
