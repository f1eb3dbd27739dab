// A study computed headless by the real `tmsarch-cli study` (3 sequences,
// two 60 s scenarios) opened in the window: the table, the Pareto chart, the
// drawing, the valve schedule and the time series show what the directory
// holds; a click on a Pareto point shows that architecture everywhere; an
// incomplete, newer or inconsistent directory is refused with a message and
// changes nothing; results go out of date when the project changes.
#include <qcustomplot.h>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <functional>
#include <map>

#include "core/model/ArchitectureFile.h"
#include "core/model/ProjectFile.h"
#include "core/study/StudyDirectoryReader.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/main/StudyDirectoryLoad.h"
#include "ui/results/ArchitectureComparison.h"
#include "ui/results/ArchitectureScene.h"
#include "ui/results/ArchitectureTablePanel.h"
#include "ui/results/ArchitectureViewPanel.h"
#include "ui/results/ParetoChart.h"
#include "ui/results/PremiseBanner.h"
#include "ui/results/ResultsBanner.h"
#include "ui/results/TimeSeriesPanel.h"
#include "ui/study/StudyResults.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

// One column of a time-series CSV, read here without the application's reader.
QVector<double> csvColumn(const QString& path, const QString& column) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QStringList header = QString::fromUtf8(f.readLine()).trimmed().split(',');
  const int c = static_cast<int>(header.indexOf(column));
  QVector<double> out;
  while (c >= 0 && !f.atEnd()) {
    const QStringList fields = QString::fromUtf8(f.readLine()).trimmed().split(',');
    if (fields.size() > c) out << fields[c].toDouble();
  }
  return out;
}

QCPGraph* graphNamed(QCustomPlot* plot, const QString& name) {
  for (int g = 0; g < plot->graphCount(); ++g)
    if (plot->graph(g)->name() == name) return plot->graph(g);
  return nullptr;
}

bool copyDirectory(const QString& from, const QString& to) {
  QDir().mkpath(to);
  const QDir source(from);
  for (const QFileInfo& e : source.entryInfoList(QDir::NoDotAndDotDot | QDir::AllEntries)) {
    const QString target = QDir(to).filePath(e.fileName());
    if (e.isDir() ? !copyDirectory(e.filePath(), target) : !QFile::copy(e.filePath(), target)) return false;
  }
  return true;
}

// The values the bar of the window's progress dialog takes while `action`
// runs, and its maximum at the last of them.
struct BarSteps {
  QVector<int> values;
  int maximum = -1;
};

BarSteps watchProgress(QWidget* window, const std::function<void()>& action) {
  BarSteps steps;
  QTimer poll;
  poll.setInterval(1);
  QObject::connect(&poll, &QTimer::timeout, window, [&] {
    auto* dialog = window->findChild<QProgressDialog*>();
    auto* bar = dialog ? dialog->findChild<QProgressBar*>() : nullptr;
    if (!bar) return;
    poll.stop();
    QObject::connect(bar, &QProgressBar::valueChanged, window, [&steps, bar](int value) {
      // reset() at the end puts the bar below its minimum: not a step.
      if (value < bar->minimum()) return;
      steps.values << value;
      steps.maximum = bar->maximum();
    });
  });
  poll.start();
  action();
  return steps;
}

bool increasing(const QVector<int>& values) {
  for (qsizetype i = 1; i < values.size(); ++i)
    if (values[i] < values[i - 1]) return false;
  return true;
}

}  // namespace

class StudyDirectoryTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir scratch_;
  QString studyDir_;
  Project project_;

  // A copy of the study directory to break in one way.
  QString brokenCopy(const QString& name) {
    const QString dir = scratch_.filePath(name);
    if (!copyDirectory(studyDir_, dir)) return {};
    return dir;
  }

 private slots:
  void initTestCase() {
    test::isolateSettings();
    QVERIFY(scratch_.isValid());
    project_ = test::tinyStudyProject(3);
    project_.name = "tiny study from the command line";
    const QString projectPath = scratch_.filePath("tiny.json");
    saveProject(project_, projectPath.toStdString());
    studyDir_ = scratch_.filePath("study");
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(QStringLiteral(TMSARCH_CLI),
              {"study", "--project", projectPath, "--out", studyDir_, "--no-pdf", "--threads", "2"});
    QVERIFY(cli.waitForFinished(180000));
    // Exit 1 only says that some architecture failed verification.
    QVERIFY2(cli.exitCode() == 0 || cli.exitCode() == 1, cli.readAll().constData());
    QVERIFY(QFile::exists(studyDir_ + "/run.json"));
  }

  void clickingAParetoPointShowsItsDrawingScheduleAndTimeSeries() {
    MainWindow w;
    w.setQuietErrors(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openStudyResults(studyDir_));

    // The project it was run on replaced the default one.
    QVERIFY(w.document()->project() == project_);
    QVERIFY(!w.document()->isModified());
    QCOMPARE(w.tabs()->currentIndex(), int(MainWindow::ResultsTab));
    QCOMPARE(w.resultsBanner()->state(), ResultsBanner::State::Loaded);
    QVERIFY(w.resultsBanner()->text().contains(QDir(studyDir_).absolutePath()));
    QVERIFY(w.results()->isFinal());
    const int archCount = static_cast<int>(QDir(studyDir_ + "/architectures").entryList({"*.json"}).size());
    QVERIFY(archCount >= 2);
    QCOMPARE(w.results()->count(), archCount);
    QCOMPARE(w.architectureTable()->table()->model()->rowCount(), archCount);
    QVERIFY(w.exportAction()->isEnabled());

    // The comparison of two reopened architectures has the heat each run
    // delivered (read from results.json, not left at zero).
    {
      std::vector<int> ok;
      for (int r = 0; r < w.results()->count(); ++r)
        if (w.results()->at(r)->verified) ok.push_back(r);
      QVERIFY(ok.size() >= 2);
      int heatRows = 0;
      for (const ComparisonRow& row :
           compareArchitectures(w.document()->project(), *w.results()->at(ok[0]), *w.results()->at(ok[1])))
        if (row.quantity == QStringLiteral("heat to cabin [kWh]") && row.first && row.second) {
          ++heatRows;
          QVERIFY2(*row.first != 0 || *row.second != 0, qPrintable(row.scenario));
        }
      QVERIFY(heatRows >= 1);
    }

    ParetoChart* chart = w.paretoChart();
    QCoreApplication::processEvents();
    const std::vector<int> front = chart->frontRows();
    QVERIFY(!front.empty());
    std::vector<int> studyFront;
    for (int r = 0; r < w.results()->count(); ++r)
      if (w.results()->at(r)->pareto) studyFront.push_back(r);
    QCOMPARE(front, studyFront);

    // A front point, preferably not the one selected at start, with no
    // other point under the cursor.
    const std::vector<int> rows = chart->plottedRows();
    int target = -1;
    for (int pass = 0; pass < 2 && target < 0; ++pass)
      for (int r : front) {
        if (pass == 0 && r == w.selection()->current()) continue;
        bool alone = true;
        for (int o : rows)
          if (o != r && QLineF(*chart->pointPixel(o), *chart->pointPixel(r)).length() < 12) alone = false;
        if (alone) {
          target = r;
          break;
        }
      }
    QVERIFY2(target >= 0, "every front point overlaps another one");
    if (w.selection()->current() == target) w.selection()->setCurrent(-1);
    QTest::mouseClick(chart->plot(), Qt::LeftButton, Qt::NoModifier, chart->pointPixel(target)->toPoint());
    QCOMPARE(w.selection()->current(), target);
    const std::string id = w.results()->at(target)->arch.id;
    QCOMPARE(w.architectureTable()->selectedRow(), target);

    // The drawing and the schedule are those of architectures/<id>.json.
    const Architecture fromFile = loadArchitecture(
        project_, (studyDir_ + "/architectures/" + QString::fromStdString(id) + ".json").toStdString());
    ArchitectureViewPanel* view = w.architectureView();
    QCOMPARE(view->shownArchitecture(), target);
    QTRY_VERIFY(!view->drawingPending());
    QCOMPARE(view->scene()->lines().size(), fromFile.lines.size());
    for (std::size_t l = 0; l < fromFile.lines.size(); ++l)
      QCOMPARE(view->scene()->lines()[l].valve, fromFile.lines[l].valve);
    QTableWidget* schedule = view->schedule();
    std::vector<int> valves;
    for (int l = 0; l < static_cast<int>(fromFile.lines.size()); ++l)
      if (fromFile.lines[static_cast<std::size_t>(l)].valve) valves.push_back(l);
    QCOMPARE(schedule->rowCount(), static_cast<int>(valves.size()));
    QCOMPARE(schedule->columnCount(), static_cast<int>(fromFile.modes.size()));
    for (int c = 0; c < schedule->columnCount(); ++c) {
      const auto& closed = fromFile.modes[static_cast<std::size_t>(c)].closedValves;
      QCOMPARE(schedule->horizontalHeaderItem(c)->text(),
               QString::number(fromFile.modes[static_cast<std::size_t>(c)].mode));
      for (int r = 0; r < schedule->rowCount(); ++r) {
        const bool isClosed =
            std::find(closed.begin(), closed.end(), valves[static_cast<std::size_t>(r)]) != closed.end();
        QCOMPARE(schedule->item(r, c)->text(), isClosed ? QString("x") : QString("o"));
      }
    }

    // The time series are those of timeseries/<id>_<scenario>.csv.
    TimeSeriesPanel* series = w.timeSeries();
    for (int s = 0; s < series->scenarioChoice()->count(); ++s) {
      series->scenarioChoice()->setCurrentIndex(s);
      const QString scenario = series->scenarioChoice()->currentText();
      const QString csv =
          QStringLiteral("%1/timeseries/%2_%3.csv").arg(studyDir_, QString::fromStdString(id), scenario);
      const QVector<double> cabin = csvColumn(csv, "T_cabin_C");
      QVERIFY2(cabin.size() > 10, qPrintable(csv));
      QCPGraph* g = graphNamed(series->plot(), "cabin");  // alone: no architecture in the name
      QVERIFY2(g, qPrintable(series->graphNames().join(", ")));
      QCOMPARE(g->dataCount(), static_cast<int>(cabin.size()));
      for (int i = 0; i < cabin.size(); i += 7) QCOMPARE(g->data()->at(i)->value, cabin[i]);
    }

    // The report exports as after a study run here.
    const QString html = scratch_.filePath("from-directory.html");
    QVERIFY(w.exportReport(html));
    QFile h(html);
    QVERIFY(h.open(QIODevice::ReadOnly));
    QVERIFY(h.readAll().contains(QByteArray::fromStdString(id)));
  }

  // Opening counts the results files as one step and each time series as
  // one, up to the total, and reads what readStudyDirectory reads; the
  // window's dialog follows the count to 100 %, as it does writing a PDF.
  void openingAndExportReportTheirProgressUpTo100Percent() {
    std::vector<std::pair<std::int64_t, std::int64_t>> reports;
    const LoadedStudy loaded = loadStudyDirectory(
        studyDir_.toStdString(), 2, [&](std::int64_t done, std::int64_t total) { reports.emplace_back(done, total); });
    std::int64_t runs = 0;
    for (const ArchitectureResult& r : loaded.study.architectures)
      runs += static_cast<std::int64_t>(r.scenarios.size());
    QVERIFY(runs >= 4);
    QCOMPARE(static_cast<std::int64_t>(reports.size()), runs + 1);
    for (std::size_t i = 0; i < reports.size(); ++i)
      QCOMPARE(reports[i], std::make_pair(static_cast<std::int64_t>(i) + 1, runs + 1));
    const LoadedStudy whole = readStudyDirectory(studyDir_.toStdString());
    QCOMPARE(loaded.study.architectures.size(), whole.study.architectures.size());
    int series = 0;
    for (std::size_t a = 0; a < whole.study.architectures.size(); ++a)
      for (std::size_t s = 0; s < whole.study.architectures[a].scenarios.size(); ++s) {
        const TimeSeries& expected = whole.study.architectures[a].scenarios[s].series;
        QVERIFY(loaded.study.architectures[a].scenarios[s].series.rows == expected.rows);
        series += expected.rows.empty() ? 0 : 1;
      }
    QVERIFY(series >= 4);

    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    bool opened = false;
    const BarSteps reading = watchProgress(&w, [&] { opened = w.openStudyResults(studyDir_); });
    QVERIFY(opened);
    QCOMPARE(reading.maximum, static_cast<int>(runs + 1));
    QVERIFY(!reading.values.isEmpty());
    QCOMPARE(reading.values.last(), reading.maximum);
    QVERIFY2(increasing(reading.values), qPrintable(QString("%1").arg(reading.values.size())));

    QTemporaryDir out;
    bool written = false;
    const BarSteps writing = watchProgress(&w, [&] { written = w.exportReport(out.filePath("report.pdf")); });
    QVERIFY(written);
    QVERIFY(writing.maximum > 10);  // the document, its blocks and the file
    QCOMPARE(writing.values.last(), writing.maximum);
    QVERIFY(increasing(writing.values));
  }

  void anIncompleteDirectoryIsRefusedWithAMessage() {
    const QString noRun = brokenCopy("no-run");
    QVERIFY(QFile::remove(noRun + "/run.json"));
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The refusal is a message box naming the missing file.
    QString shown;
    // The directory is read on a thread of its own behind a busy dialog: the
    // box comes after it, so look for it until it is there.
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, &w, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      poll.stop();
      shown = box->text();
      QTest::keyClick(box, Qt::Key_Escape);
    });
    poll.start();
    QVERIFY(!w.openStudyResults(noRun));
    QVERIFY2(shown.contains("run.json is missing: the study has not finished writing this directory"),
             qPrintable(shown));
    QVERIFY(shown.contains(noRun + "/run.json"));
    QCOMPARE(w.results()->count(), 0);
    QCOMPARE(w.resultsBanner()->state(), ResultsBanner::State::Hidden);
    QVERIFY(w.document()->project() == defaultProject());

    const QString notComplete = brokenCopy("not-complete");
    QFile run(notComplete + "/run.json");
    QVERIFY(run.open(QIODevice::WriteOnly | QIODevice::Truncate));
    run.write("{\"threads\": 2}\n");
    run.close();
    w.setQuietErrors(true);
    QVERIFY(!w.openStudyResults(notComplete));
    QVERIFY2(w.statusBar()->currentMessage().contains("run.json does not say \"complete\": true"),
             qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.results()->count(), 0);
  }

  // A study tuned on the command line (docs/method.md#tuning) opens with
  // its tuned points: the chart's are the file's tuned objectives, and the
  // banner names the change to the front.
  void aStudyTunedOnTheCommandLineOpensWithItsTunedPoints() {
    Project p = project_;
    p.tuning.quantities = {{TunableKind::BatteryHeatSupply, 0, "", 25, 40, std::nullopt}};
    const QString projectPath = scratch_.filePath("tuned.json");
    saveProject(p, projectPath.toStdString());
    const QString dir = scratch_.filePath("tuned-study");
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(QStringLiteral(TMSARCH_CLI), {"study", "--project", projectPath, "--out", dir, "--no-pdf", "--threads",
                                            "2", "--tune", "--tune-budget", "3", "--tune-ranks", "0"});
    QVERIFY(cli.waitForFinished(180000));
    QVERIFY2(cli.exitCode() == 0 || cli.exitCode() == 1, cli.readAll().constData());
    QFile file(dir + "/results.json");
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject tuning = QJsonDocument::fromJson(file.readAll()).object().value("tuning").toObject();
    QVERIFY(!tuning.isEmpty());
    std::map<QString, double> written;
    for (const QJsonValue& a : tuning.value("architectures").toArray())
      if (a.toObject().value("error").isNull())
        written[a.toObject().value("id").toString()] = a.toObject().value("tuned_objective").toDouble();
    QVERIFY(!written.empty());

    MainWindow w;
    w.setQuietErrors(true);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openStudyResults(dir));
    ParetoChart* chart = w.paretoChart();
    QCOMPARE(chart->tunedRows().size(), written.size());
    for (int row : chart->tunedRows()) {
      const QString id = QString::fromStdString(w.results()->at(row)->arch.id);
      QVERIFY2(written.count(id), qPrintable(id));
      QCOMPARE(*chart->tunedValue(row), written[id]);
    }
    QVERIFY(chart->legendEntries().contains("tuned"));
    QVERIFY2(chart->premiseBanner()->summary().contains(
                 QString("Tuned %1: entered the front").arg(tuning.value("candidates").toInt())),
             qPrintable(chart->premiseBanner()->summary()));
  }

  void aNewerFormatOrAnotherProjectIsRefused() {
    MainWindow w;
    w.setQuietErrors(true);
    const QString newer = brokenCopy("newer");
    {
      QFile f(newer + "/results.json");
      QVERIFY(f.open(QIODevice::ReadOnly));
      QByteArray text = f.readAll().replace("tmsarch-results/1", "tmsarch-results/7");
      f.close();
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(text);
    }
    QVERIFY(!w.openStudyResults(newer));
    QVERIFY2(w.statusBar()->currentMessage().contains("written by a newer tmsarch (format tmsarch-results/7"),
             qPrintable(w.statusBar()->currentMessage()));

    const QString other = brokenCopy("other-project");
    Project renamed = project_;
    renamed.name = "someone else's car";
    saveProject(renamed, (other + "/project.json").toStdString());
    QVERIFY(!w.openStudyResults(other));
    QVERIFY2(w.statusBar()->currentMessage().contains("the files are of two studies"),
             qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.results()->count(), 0);
  }

  void unsavedEditsAreAskedAboutAndEditsMakeTheResultsOutOfDate() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document()->edit("rename", [](Project& p) { p.name = "my unsaved car"; });
    int asked = 0;
    w.setUnsavedChangesPrompt([&] {
      ++asked;
      return QMessageBox::Cancel;
    });
    QVERIFY(!w.openStudyResults(studyDir_));
    QCOMPARE(asked, 1);
    QCOMPARE(w.document()->project().name, std::string("my unsaved car"));
    QCOMPARE(w.results()->count(), 0);
    w.setUnsavedChangesPrompt([&] { return QMessageBox::Discard; });
    QVERIFY(w.openStudyResults(studyDir_));
    QVERIFY(w.document()->project() == project_);

    // An edit in the Scenarios tab makes them out of date; undo makes them current again.
    w.document()->edit("warmer", [](Project& p) { p.scenarios[0].ambient_C += 5; });
    QCOMPARE(w.resultsBanner()->state(), ResultsBanner::State::OutOfDate);
    QVERIFY(w.resultsBanner()->text().contains("Results are out of date — Run again"));
    QVERIFY(w.resultsBanner()->runAgainButton()->isVisible());
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w.resultsBanner()->state(), ResultsBanner::State::Loaded);

    // New closes results of the project it replaces.
    w.newProject();
    QCOMPARE(w.results()->count(), 0);
    QCOMPARE(w.resultsBanner()->state(), ResultsBanner::State::Hidden);
  }
};

QTEST_MAIN(StudyDirectoryTest)
#include "test_ui_study_directory.moc"
