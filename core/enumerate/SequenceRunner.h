#pragma once

#include <string>
#include <vector>

#include "core/enumerate/ModeRouter.h"
#include "core/enumerate/PortGraph.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"

namespace tmsarch {

// What every search shares: the mode analyses and one router per mode.
struct EnumerationContext {
  EnumerationContext(const Project& project, const std::string& file);
  const Project& project;
  std::vector<ModeAnalysis> analyses;  // per mode index
  std::vector<ModeRouter> routers;     // per mode index
  PortGraph initialGraph() const { return PortGraph(static_cast<int>(project.components.size())); }
};

// The graph after some modes and the routing of each mode added so far.
struct SequenceRun {
  PortGraph graph;
  std::vector<PortModeRouting> routings;  // in the order the modes were added
  std::vector<int> order;                 // mode numbers in that order
};

// Mode indices not yet in `run`, minus those the graph already enables:
// these are recorded in `run` at once (docs/method.md#enumeration: modes that the current state
// enables are dropped). Dropping never changes the graph, so a mode dropped
// here needs no lines whenever the sequence would have reached it, unless a
// later line changed its cheapest cycles; dropping early makes sequences and
// the exhaustive search explore exactly the same states.
void dropEnabledModes(const EnumerationContext& ctx, SequenceRun& run, std::vector<int>& remaining);

// Runs one sequence of mode indices (sampling, docs/method.md#enumeration) with the given tie
// choice, dropping enabled modes after every mode that added lines.
SequenceRun runSequence(const EnumerationContext& ctx, const std::vector<int>& modeIndices,
                        const AugmentationChooser& choose);

}  // namespace tmsarch
