#pragma once

#include <csignal>

#include "core/model/Progress.h"

namespace tmsarch::cli {

// While alive, SIGINT (Ctrl-C) and SIGTERM set a flag instead of ending the
// process, so a command can stop at its next check, remove what it staged
// and exit 130 having written nothing (docs/method.md#faults). Restores the
// previous handlers when destroyed. One at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const CancelFlag* flag() const;
  bool interrupted() const;

 private:
  struct sigaction previousInt_ {};
  struct sigaction previousTerm_ {};
};

// The exit status of a command stopped by SIGINT or SIGTERM, as a shell
// reports a process ended by Ctrl-C.
constexpr int kExitInterrupted = 130;

}  // namespace tmsarch::cli
