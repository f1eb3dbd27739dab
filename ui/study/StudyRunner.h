#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "core/model/Progress.h"
#include "core/study/Study.h"

namespace tmsarch::ui {

// Runs the study pipeline (runStudy) on a worker thread over an
// immutable copy of the project, and delivers its progress, each finished
// architecture and the final result as queued signals on the thread that
// owns the runner. Progress reports are coalesced: however fast the stages
// report, the GUI thread gets at most one pending progress event per run.
class StudyRunner : public QObject {
  Q_OBJECT
 public:
  explicit StudyRunner(QObject* parent = nullptr);
  ~StudyRunner() override;  // cancels a running study and waits for it

  // False when a study is already running.
  bool start(const Project& project, const StudyOptions& options = {});
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  void started();
  void progress(const QString& stage, qint64 done, qint64 total, const QString& detail);
  void architectureDone(std::shared_ptr<const tmsarch::ArchitectureResult> result);
  void finished(std::shared_ptr<const tmsarch::StudyResult> result);
  void failed(const QString& message);  // unusable input or a pipeline error; nothing to show

 private:
  void reportProgress(int run, const ProgressReport& report);
  void flushProgress(int run);
  void joinWorker();

  std::thread worker_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  int run_ = 0;  // generation: events of an earlier run are dropped
  std::mutex progressMutex_;
  std::map<std::string, ProgressReport> pendingProgress_;
  bool flushPending_ = false;
};

}  // namespace tmsarch::ui
