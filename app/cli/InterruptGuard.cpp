#include "app/cli/InterruptGuard.h"

namespace tmsarch::cli {
namespace {

CancelFlag interruptFlag{false};

extern "C" void onInterrupt(int) {
  interruptFlag.store(true);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  interruptFlag.store(false);
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

const CancelFlag* InterruptGuard::flag() const {
  return &interruptFlag;
}

bool InterruptGuard::interrupted() const {
  return interruptFlag.load();
}

}  // namespace tmsarch::cli
