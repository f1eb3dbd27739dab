#include "ui/main/BackgroundTask.h"

#include <QEventLoop>
#include <QPointer>
#include <QProgressDialog>
#include <QThread>
#include <algorithm>
#include <exception>
#include <memory>

namespace tmsarch::ui {

void runInBackground(QWidget* parent, const QString& what, const std::function<void(const TaskProgress&)>& work) {
  std::exception_ptr failure;
  QEventLoop loop;
  QProgressDialog progress(what, QString(), 0, 0, parent);
  progress.setWindowTitle(QObject::tr("tmsarch"));
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  progress.setCancelButton(nullptr);
  // The dialog stays until the work has returned, even at 100 %.
  progress.setAutoReset(false);
  progress.setAutoClose(false);
  progress.setValue(0);
  // Steps arrive from the work's thread and are shown on the GUI thread, in
  // the order they were reported; a step never moves the bar back.
  QPointer<QProgressDialog> dialog(&progress);
  const TaskProgress report = [dialog](std::int64_t done, std::int64_t total) {
    QMetaObject::invokeMethod(
        dialog,
        [dialog, done, total] {
          if (!dialog || total <= 0) return;
          // QProgressDialog counts in int: large totals are scaled to 10 000 steps.
          const std::int64_t scale = std::max<std::int64_t>(1, total / 10000);
          const int maximum = static_cast<int>(total / scale);
          const int value = static_cast<int>(std::clamp<std::int64_t>(done, 0, total) / scale);
          if (dialog->maximum() != maximum) dialog->setRange(0, maximum);
          if (value > dialog->value()) dialog->setValue(value);
        },
        Qt::QueuedConnection);
  };
  std::unique_ptr<QThread> thread(QThread::create([&] {
    try {
      work(report);
    } catch (...) {
      failure = std::current_exception();
    }
  }));
  QObject::connect(thread.get(), &QThread::finished, &loop, &QEventLoop::quit, Qt::QueuedConnection);
  thread->start();
  loop.exec(QEventLoop::ExcludeUserInputEvents);
  thread->wait();
  progress.reset();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace tmsarch::ui
