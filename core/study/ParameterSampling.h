#pragma once

#include <cstdint>

#include "core/model/Project.h"

namespace tmsarch {

// Sample `sample` of the robust front (docs/method.md#robust-front): a copy
// of `project` whose uncertain parameters are each multiplied by a factor
// drawn uniformly from [1 - s, 1 + s], s the spread of its class in
// project.uncertainty. The draws depend on (seed, sample) only, and one
// number is drawn for every uncertain parameter even when its spread is 0,
// so that changing one spread leaves the draws of the others as they were.
// A perturbed value is kept inside the parameter's valid range.
Project perturbedProject(const Project& project, std::uint64_t seed, int sample);

}  // namespace tmsarch
