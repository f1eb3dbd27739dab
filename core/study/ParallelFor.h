#pragma once

#include <cstddef>
#include <functional>

#include "core/model/Progress.h"

namespace tmsarch {

// Runs task(i) for i in [0, count) on `threads` workers (the calling thread
// is one of them). Workers take indices in increasing order, so with one
// thread the order is sequential; results must go to per-index slots so that
// they never depend on the thread count. Stops handing out indices once
// `cancel` is set. `task` must not throw.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& task,
                 const CancelFlag* cancel);

}  // namespace tmsarch
