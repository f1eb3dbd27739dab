#include "ui/study/StudyRunner.h"

#include <QMetaObject>
#include <exception>

#include "core/model/Diagnostic.h"

namespace tmsarch::ui {

StudyRunner::StudyRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const tmsarch::ArchitectureResult>>();
  qRegisterMetaType<std::shared_ptr<const tmsarch::StudyResult>>();
}

StudyRunner::~StudyRunner() {
  cancel_ = true;
  joinWorker();
}

void StudyRunner::joinWorker() {
  if (worker_.joinable()) worker_.join();
}

bool StudyRunner::start(const Project& project, const StudyOptions& options) {
  if (running_) return false;
  joinWorker();  // the previous run has delivered its result; reap its thread
  cancel_ = false;
  running_ = true;
  const int run = ++run_;
  {
    std::lock_guard lock(progressMutex_);
    pendingProgress_.clear();
    flushPending_ = false;
  }
  emit started();
  // Everything the worker touches is its own copy or thread-safe.
  worker_ = std::thread([this, run, project, options] {
    StudyCallbacks callbacks;
    callbacks.progress = [this, run](const ProgressReport& r) { reportProgress(run, r); };
    callbacks.architectureDone = [this, run](const ArchitectureResult& r) {
      auto copy = std::make_shared<const ArchitectureResult>(r);
      QMetaObject::invokeMethod(
          this,
          [this, run, copy] {
            if (run == run_) emit architectureDone(copy);
          },
          Qt::QueuedConnection);
    };
    std::shared_ptr<const StudyResult> result;
    QString error;
    try {
      result = std::make_shared<const StudyResult>(runStudy(project, options, callbacks, &cancel_));
    } catch (const InputError& e) {
      error = QString::fromStdString(formatDiagnostics(e.diagnostics()));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, run, result, error] {
          if (run != run_) return;
          flushProgress(run);
          running_ = false;
          if (result)
            emit finished(result);
          else
            emit failed(error);
        },
        Qt::QueuedConnection);
  });
  return true;
}

void StudyRunner::cancel() {
  if (running_) cancel_ = true;
}

void StudyRunner::reportProgress(int run, const ProgressReport& report) {
  {
    std::lock_guard lock(progressMutex_);
    pendingProgress_[report.stage] = report;
    if (flushPending_) return;
    flushPending_ = true;
  }
  QMetaObject::invokeMethod(
      this, [this, run] { flushProgress(run); }, Qt::QueuedConnection);
}

void StudyRunner::flushProgress(int run) {
  std::map<std::string, ProgressReport> reports;
  {
    std::lock_guard lock(progressMutex_);
    reports.swap(pendingProgress_);
    flushPending_ = false;
  }
  if (run != run_) return;
  for (const auto& [stage, r] : reports)
    emit progress(QString::fromStdString(stage), r.done, r.total, QString::fromStdString(r.detail));
}

}  // namespace tmsarch::ui
