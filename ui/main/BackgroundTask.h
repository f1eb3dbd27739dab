#pragma once

#include <QString>
#include <cstdint>
#include <functional>

class QWidget;

namespace tmsarch::ui {

// What a background task tells its dialog: `done` of `total` steps of real
// work (files read, report blocks drawn). Thread-safe; call it from the
// work's thread as often as a step ends.
using TaskProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// Runs `work` on a thread of its own while the window goes on painting: a
// progress dialog, modal to `parent`, says what is being done after a short
// moment (a quick task shows none) and how far it is, in per cent of the
// steps the work reports (a busy bar until it reports a total). Returns when
// the work is done; an exception it threw is thrown again here, on the GUI
// thread. For the long file operations (reading a study directory, writing a
// report) whose caller needs their outcome before going on.
void runInBackground(QWidget* parent, const QString& what, const std::function<void(const TaskProgress&)>& work);

}  // namespace tmsarch::ui
