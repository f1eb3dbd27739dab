#include "core/enumerate/SequenceRunner.h"

#include <algorithm>

namespace tmsarch {

EnumerationContext::EnumerationContext(const Project& p, const std::string& file)
    : project(p), analyses(analyzeModes(p, file)) {
  routers.reserve(analyses.size());
  for (const auto& a : analyses) routers.emplace_back(p, a, file);
}

void dropEnabledModes(const EnumerationContext& ctx, SequenceRun& run, std::vector<int>& remaining) {
  std::vector<int> still;
  for (int m : remaining) {
    PortModeRouting routing;
    if (ctx.routers[m].enabled(run.graph, &routing)) {
      run.routings.push_back(std::move(routing));
      run.order.push_back(ctx.routers[m].modeNumber());
    } else {
      still.push_back(m);
    }
  }
  remaining = std::move(still);
}

SequenceRun runSequence(const EnumerationContext& ctx, const std::vector<int>& modeIndices,
                        const AugmentationChooser& choose) {
  SequenceRun run{ctx.initialGraph(), {}, {}};
  std::vector<int> remaining = modeIndices;
  dropEnabledModes(ctx, run, remaining);  // modes without heat transfers
  while (!remaining.empty()) {
    const int m = remaining.front();
    remaining.erase(remaining.begin());
    auto outcome = ctx.routers[m].route(run.graph, choose);
    run.graph = std::move(outcome.graph);
    run.routings.push_back(std::move(outcome.routing));
    run.order.push_back(ctx.routers[m].modeNumber());
    if (outcome.addedLines) dropEnabledModes(ctx, run, remaining);
  }
  return run;
}

}  // namespace tmsarch
