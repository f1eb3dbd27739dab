// Edits survive a crash (ui/document/RecoveryFile): a real child process
// edits a project and is killed with SIGKILL before saving; the next start
// offers the edits back, saying from when. Saving or quitting cleanly leaves
// no recovery file. A project of an earlier schema version opens with a
// notice and is written in the current version only when saved.
#include <signal.h>

#include <QApplication>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <cstring>

#include "core/model/ProjectFile.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/document/ProjectDocument.h"
#include "ui/document/RecoveryFile.h"
#include "ui/main/MainWindow.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

constexpr const char* kEditedName = "edited just before the crash";

QByteArray readBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The child: opens PROJECT in the real window, edits it, says where the
// recovery file is once it is written, and waits to be killed.
int childEdits(int argc, char** argv, const char* project) {
  QApplication app(argc, argv);
  test::isolateSettings();
  MainWindow window;
  window.setQuietErrors(true);
  window.show();
  if (!window.openProject(QString::fromLocal8Bit(project))) return 3;
  QObject::connect(window.recoveryFile(), &RecoveryFile::written, [](const QString& path) {
    std::printf("RECOVERY %s\n", path.toLocal8Bit().constData());
    std::fflush(stdout);
  });
  window.document()->edit(QStringLiteral("rename"), [](Project& p) { p.name = kEditedName; });
  return QApplication::exec();
}

}  // namespace

class RecoveryTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::isolateSettings();
    QVERIFY(recoveryDir_.isValid());
    qputenv("TMSARCH_RECOVERY_DIR", recoveryDir_.path().toLocal8Bit());
    qputenv("TMSARCH_AUTOSAVE_INTERVAL_MS", "200");
  }

  void init() {
    for (const QString& f : QDir(recoveryDir_.path()).entryList(QDir::Files)) QFile::remove(recoveryDir_.filePath(f));
  }

  void defaultIntervalIsThirtySeconds() {
    const QByteArray saved = qgetenv("TMSARCH_AUTOSAVE_INTERVAL_MS");
    qunsetenv("TMSARCH_AUTOSAVE_INTERVAL_MS");
    QCOMPARE(RecoveryFile::intervalMs(), 30000);
    qputenv("TMSARCH_AUTOSAVE_INTERVAL_MS", saved);
    QCOMPARE(RecoveryFile::intervalMs(), 200);
  }

  void killedChildsEditIsRestoredOnTheNextStart() {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("truck.json"));
    QVERIFY(QFile::copy(QStringLiteral(TMSARCH_TEST_DATA_DIR "/projects/valid-small.json"), project));
    const QByteArray before = readBytes(project);

    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--child-edits"), project});
    QVERIFY2(child.waitForStarted(30000), qPrintable(child.errorString()));
    QString recovery;
    // Generous: the child starts a whole window, under the sanitizers too.
    for (int waited = 0; recovery.isEmpty() && waited < 120; ++waited) {
      child.waitForReadyRead(1000);
      while (child.canReadLine()) {
        const QString line = QString::fromLocal8Bit(child.readLine()).trimmed();
        if (line.startsWith(QStringLiteral("RECOVERY "))) recovery = line.mid(9);
      }
      QVERIFY2(child.state() == QProcess::Running, "the child ended before it wrote its recovery file");
    }
    QVERIFY2(!recovery.isEmpty(), "the child never wrote a recovery file");
    QVERIFY(QFile::exists(recovery));
    QVERIFY(::kill(static_cast<pid_t>(child.processId()), SIGKILL) == 0);
    QVERIFY(child.waitForFinished(30000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QVERIFY(QFile::exists(recovery));      // a kill runs no clean-up
    QCOMPARE(readBytes(project), before);  // nothing was saved

    // The next start.
    MainWindow window;
    window.setQuietErrors(true);
    QString question;
    window.setRecoveryPrompt([&](const QString& q) {
      question = q;
      return true;
    });
    QVERIFY(window.offerRecovery());
    QVERIFY2(question.contains(project), qPrintable(question));
    QVERIFY2(question.contains(QStringLiteral("They were kept on ")), qPrintable(question));
    QVERIFY2(question.contains(QString::number(QDate::currentDate().year())), qPrintable(question));
    QCOMPARE(window.document()->project().name, std::string(kEditedName));
    QCOMPARE(window.document()->filePath(), project);
    QVERIFY(window.document()->isModified());  // restored, not saved
    QVERIFY(!QFile::exists(recovery));         // offered once
    // Undo goes back to the project as saved.
    window.document()->undoStack()->undo();
    QCOMPARE(window.document()->project(), loadProject(project.toStdString()));
    QVERIFY(!window.offerRecovery());  // nothing left
  }

  void declinedEditsAreNotOfferedAgain() {
    {
      ProjectDocument doc;
      RecoveryFile file(&doc);
      doc.edit(QStringLiteral("rename"), [](Project& p) { p.name = "declined"; });
      file.writeNow();
      QVERIFY(QFile::exists(file.path()));
      // Pretend the process died: rename the file to a pid that cannot run.
      QVERIFY(QFile::rename(file.path(), recoveryDir_.filePath(QStringLiteral("recovery-999999999.json"))));
    }
    MainWindow window;
    bool asked = false;
    window.setRecoveryPrompt([&](const QString&) { return !(asked = true); });
    QVERIFY(!window.offerRecovery());
    QVERIFY(asked);
    QVERIFY(window.document()->project() == defaultProject());
    QVERIFY(QDir(recoveryDir_.path()).entryList(QDir::Files).isEmpty());
  }

  void savingAndCleanQuitRemoveTheRecoveryFile() {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.json"));
    QString path;
    {
      MainWindow window;
      window.setQuietErrors(true);
      path = window.recoveryFile()->path();
      QSignalSpy written(window.recoveryFile(), &RecoveryFile::written);
      window.document()->edit(QStringLiteral("rename"), [](Project& p) { p.name = "one"; });
      QVERIFY(!QFile::exists(path));  // not before the interval
      QVERIFY(written.wait(10000));
      QVERIFY(QFile::exists(path));
      QVERIFY(window.saveProjectTo(project));
      QVERIFY(!QFile::exists(path));
      window.document()->edit(QStringLiteral("rename"), [](Project& p) { p.name = "two"; });
      QVERIFY(written.wait(10000));
      QVERIFY(QFile::exists(path));
      // Undo back to the saved state leaves nothing to recover.
      window.document()->undoStack()->undo();
      QVERIFY(!QFile::exists(path));
      window.document()->edit(QStringLiteral("rename"), [](Project& p) { p.name = "three"; });
      QVERIFY(written.wait(10000));
    }
    QVERIFY(!QFile::exists(path));  // the window closed cleanly
  }

  void projectOfAnEarlierVersionSaysItWasMigrated() {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("old.json"));
    QVERIFY(QFile::copy(QStringLiteral(TMSARCH_TEST_DATA_DIR "/history/default-project-cb8bbc9.json"), project));
    QFile::setPermissions(project, QFile::ReadOwner | QFile::WriteOwner);
    const QByteArray before = readBytes(project);
    MainWindow window;
    window.setQuietErrors(true);
    QVERIFY(window.openProject(project));
    QCOMPARE(window.document()->migration().fromVersion, 1);
    QCOMPARE(window.document()->migration().warnings.size(), std::size_t(12));
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("migrated from schema version 1")),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(!window.document()->isModified());
    QCOMPARE(readBytes(project), before);  // opening does not rewrite it
    QVERIFY(window.saveProjectTo(project));
    QVERIFY(!window.document()->migration().migrated());
    ProjectMigration m;
    loadProject(project.toStdString(), &m);
    QCOMPARE(m.fromVersion, Project::kSchemaVersion);
    QVERIFY(m.warnings.empty());
  }

 private:
  QTemporaryDir recoveryDir_;
};

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--child-edits") == 0) return childEdits(argc, argv, argv[2]);
  QApplication app(argc, argv);
  RecoveryTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_ui_recovery.moc"
