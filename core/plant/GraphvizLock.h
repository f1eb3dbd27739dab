#pragma once

#include <mutex>

namespace tmsarch {

// Graphviz keeps global state (its parser, layout engines and renderers are
// not thread-safe): every call into libgvc/libcgraph holds this mutex.
std::mutex& graphvizMutex();

}  // namespace tmsarch
