#pragma once

#include <string>

#include "core/model/Architecture.h"

namespace tmsarch {

// Canonical form of a reduced architecture (docs/method.md#canonical-form): two architectures get
// the same encoding exactly when their multigraphs are isomorphic with
// every component node keeping its component and junctions interchangeable.
// The multigraph is made simple by subdividing every line with a vertex of
// its own colour class, so parallel lines count; nauty's canonical labelling
// of that coloured graph (components as singleton cells in component order,
// then the junction cell, then the line cell) is the encoding.
struct CanonicalForm {
  std::string encoding;  // exact: the set key for deduplication
  std::string digest;    // 32 hex digits of `encoding`, stored in Architecture::canonicalForm
};

CanonicalForm canonicalForm(const Architecture& arch);

// Frees nauty's per-thread work arrays; a thread that computed canonical
// forms calls it before it ends, or the arrays leak with the thread.
void releaseCanonicalFormBuffers();

}  // namespace tmsarch
