#pragma once

#include <sundials/sundials_nvector.h>

namespace tmsarch {

// Replaces the hot operations of a serial N_Vector (and of every vector
// CVODE clones from it) with plain loops the compiler optimises. The
// distribution's SUNDIALS build spends most of a step in unoptimised vector
// kernels for our ~70-state systems (measured with perf on
// tests/bench/SimBench.cpp).
void useFastSerialOperations(N_Vector v);

}  // namespace tmsarch
