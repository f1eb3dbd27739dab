#include "core/plant/GraphvizLock.h"

namespace tmsarch {

std::mutex& graphvizMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace tmsarch
