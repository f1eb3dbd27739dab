#pragma once

#include "tests/core/study/SyntheticStudy.h"

namespace tmsarch::testing {

// A study whose front follows a planted structural rule: 20 verified
// architectures, each a copy of the synthetic study's arch-001 (the same
// runs, so no flow metric can tell them apart). Architecture k carries valves
// on r = k % 4 of its three loop lines, so every mode's loop passes r valves,
// and is on the front iff r <= 2 (15 in, 5 out). Its in-line valve count
// (k * 7) % 5, T-junctions k / 4 and line length 3 + k / 4 m are noise:
// every combination with r occurs once, so no test on them is pure.
inline StudyResult plantedStudy(const Project& p) {
  const StudyResult base = syntheticStudy(p);
  StudyResult study = base;
  study.architectures.clear();
  for (int k = 0; k < 20; ++k) {
    ArchitectureResult r = base.architectures.front();
    const int passed = k % 4;
    r.arch.id = std::string("arch-") + (k + 1 < 10 ? "00" : "0") + std::to_string(k + 1);
    for (int line = 0; line < 3; ++line) r.arch.lines[static_cast<std::size_t>(line)].valve = passed > line;
    r.arch.lines[0].length_m = 1.0 + k / 4;
    r.arch.complexity.valves = (k * 7) % 5;
    r.arch.complexity.tJunctions = k / 4;
    r.arch.complexity.factor = r.arch.complexity.valves + r.arch.complexity.tJunctions;
    r.pareto = passed <= 2;
    study.architectures.push_back(r);
  }
  return study;
}

}  // namespace tmsarch::testing
