// Problems in the user's words: no JSON pointers, file keys, document links
// or equation numbers in the GUI; a panel lists every problem of the project
// and a double click takes the user to it; an invalid cell is marked on the
// cell itself. Driven with real mouse and keyboard events.
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QListWidget>
#include <QTableWidget>
#include <QTest>

#include <QRegularExpression>
#include <cmath>
#include <functional>
#include <limits>

#include "core/model/ModeAnalysis.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectValidator.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/components/ComponentLibraryEditor.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/modes/ModeEditor.h"
#include "ui/scenarios/ScenarioEditor.h"
#include "ui/scenarios/ScenarioTable.h"
#include "ui/widgets/ProblemsPanel.h"
#include "ui/widgets/UserWords.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

constexpr int kBatteryColumn = 6;  // Battery₀ [°C] of the scenario tables

int rowStartingWith(ProblemsPanel* panel, const QString& start) {
  for (int r = 0; r < panel->count(); ++r)
    if (panel->item(r)->text().startsWith(start)) return r;
  return -1;
}

void doubleClickRow(ProblemsPanel* panel, int row) {
  panel->scrollToItem(panel->item(row));
  const QPoint at = panel->visualItemRect(panel->item(row)).center();
  QTest::mouseClick(panel->viewport(), Qt::LeftButton, Qt::NoModifier, at);
  QTest::mouseDClick(panel->viewport(), Qt::LeftButton, Qt::NoModifier, at);
}

// What must never reach the GUI.
void verifyInUserWords(const QString& text) {
  for (const char* banned : {"/modes", "/scenarios", "/components", "/study", "{", "}", "Eq.", "docs/", "_C"})
    QVERIFY2(!text.contains(QLatin1String(banned)), qPrintable(QString("\"%1\" in: %2").arg(banned, text)));
}

// One rule of the project validator: what breaks it, where the validator
// says the problem is, a piece of its message that tells it from the other
// rules at that place, and the names and values the user must read in it.
struct BrokenRule {
  const char* rule;
  std::function<void(Project&)> breakIt;
  std::string where;
  std::string messagePart;
  QStringList mustSay;
};

// Raw file spellings and leftovers of the translation into words.
QString firstRawWord(const QString& text) {
  static const QRegularExpression raw(
      QStringLiteral(
          R"((an entry|\bnull\b|\bnan\b|\binf\b|\d[eE][+-]?\d|[{}]|degC|\b[a-z][a-z0-9]*_[A-Za-z0-9_]+\b|)"
          R"(/(modes|components|scenarios|pump_priority|parameters|study|uncertainty|brushes|objective)\b))"),
      QRegularExpression::CaseInsensitiveOption);
  const QRegularExpressionMatch m = raw.match(text);
  return m.hasMatch() ? m.captured() : QString();
}

}  // namespace

class ProblemsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  // Every rule of ProjectValidator.cpp (and the mode analysis and objective
  // checks it runs), broken one at a time in the default project, read as
  // the problem panel shows it: the component, mode and value names stay,
  // no file key, pointer, "null", "nan" or exponent is left.
  void everyValidationRuleIsSaidInTheUsersWords() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto edge = [](const Project& p, const char* from, const char* to) {
      return HeatTransfer{p.componentIndex(from), p.componentIndex(to)};
    };
    const std::vector<BrokenRule> rules = {
        {"no components", [](Project& p) { p.components.clear(); }, "/components", "no components", {"components"}},
        {"duplicate id", [](Project& p) { p.components[1].id = "LCC"; }, "/components/1/id", "duplicate", {"LCC"}},
        {"duplicate name",
         [](Project& p) { p.components[1].name = p.components[0].name; },
         "/components/1/name",
         "duplicate",
         {QString::fromStdString(defaultProject().components[0].name)}},
        {"empty id", [](Project& p) { p.components[2].id.clear(); }, "/components/2/id", "empty", {"id"}},
        {"long id",
         [](Project& p) { p.components[2].id = std::string(40, 'C'); },
         "/components/2/id",
         "longer",
         {QString(40, 'C'), "32"}},
        {"id characters", [](Project& p) { p.components[2].id = "CA B"; }, "/components/2/id", "characters", {"CA B"}},
        {"junction id",
         [](Project& p) { p.components[2].id = "J12"; },
         "/components/2/id",
         "reserved",
         {"J12", "J12X"}},
        {"parameter out of range",
         [](Project& p) { p.components[4].params["motor_loss_share"] = 5; },
         "/components/4/params/motor_loss_share",
         "out of range",
         {"Component DT", "motor loss share", "5", "0 and 1"}},
        {"parameter NaN",
         [&](Project& p) { p.components[4].params["motor_loss_share"] = nan; },
         "/components/4/params/motor_loss_share",
         "NaN",
         {"Component DT", "not a number"}},
        {"parameter infinite",
         [&](Project& p) { p.components[4].params["motor_loss_share"] = inf; },
         "/components/4/params/motor_loss_share",
         "infinite",
         {"Component DT", "infinite"}},
        {"parameter negative",
         [](Project& p) { p.components[4].params["motor_loss_share"] = -0.5; },
         "/components/4/params/motor_loss_share",
         "negative",
         {"Component DT", "-0.5"}},
        {"unknown parameter",
         [](Project& p) { p.components[3].params["colour_code"] = 1; },
         "/components/3/params/colour_code",
         "no parameter",
         {"Component BAT", "colour code", "battery"}},
        {"pump out of range",
         [](Project& p) { p.components[0].pump->head_kPa = 1e7; },
         "/components/0/pump/head_kPa",
         "out of range",
         {"Component LCC", "pump head (kPa)", "10 000 000"}},
        {"loss shares",
         [](Project& p) {
           p.components[4].params["motor_loss_share"] = 0.5;
           p.components[4].params["controller_loss_share"] = 0.25;
         },
         "/components/4/params",
         "add up",
         {"Component DT", "0.75", "motor loss share", "controller loss share"}},
        {"radiator without air",
         [](Project& p) {
           p.components[5].params["fan_air_kg_per_s"] = 0;
           p.components[5].params["ram_area_m2"] = 0;
         },
         "/components/5/params",
         "no air",
         {"Component RAD1, parameters", "fan air (kg/s)", "ram area (m²)"}},
        {"resistance",
         [](Project& p) {
           p.components[2].params["dp_nominal_kPa"] = 1000;
           p.components[2].params["flow_nominal_Lpm"] = 0.01;
         },
         "/components/2/params",
         "drops",
         {"CAB", "1000", "0.01", "nominal"}},
        {"unknown pumped component", [](Project& p) { p.pumpPriority.push_back("NOPE"); }, "", "unknown", {"NOPE"}},
        {"priority without pump", [](Project& p) { p.pumpPriority.push_back("BAT"); }, "", "no pump", {"BAT"}},
        {"priority twice",
         [](Project& p) { p.pumpPriority.push_back(p.pumpPriority[0]); },
         "",
         "twice",
         {QString::fromStdString(defaultProject().pumpPriority[0])}},
        {"no modes", [](Project& p) { p.modes.clear(); }, "/modes", "no operating modes", {"modes"}},
        {"mode number",
         [](Project& p) { p.modes[0].number = 0; },
         "/modes/0/number",
         "out of range",
         {"0", "1 000 000"}},
        {"duplicate mode number",
         [](Project& p) { p.modes[1].number = p.modes[0].number; },
         "/modes/1/number",
         "duplicate",
         {QString("Mode %1").arg(defaultProject().modes[0].number)}},
        {"no heat transfers",
         [](Project& p) { p.modes[1].edges.clear(); },
         "/modes/1/edges",
         "no heat transfers",
         {QString("Mode %1").arg(defaultProject().modes[1].number), "heat transfer"}},
        {"unknown end",
         [](Project& p) { p.modes[0].edges[0].to = 99; },
         "/modes/0/edges/0",
         "does not exist",
         {QString("Mode %1").arg(defaultProject().modes[0].number), "heat transfer 1"}},
        {"self-loop",
         [](Project& p) { p.modes[0].edges[0].to = p.modes[0].edges[0].from; },
         "/modes/0/edges/0",
         "self-loop",
         {QString::fromStdString(defaultProject().components[defaultProject().modes[0].edges[0].from].id)}},
        {"duplicate heat transfer",
         [](Project& p) { p.modes[0].edges.push_back(p.modes[0].edges[0]); },
         "",
         "duplicate heat transfer",
         {"also heat transfer 1", "remove heat transfer 4"}},
        {"reverse heat transfer",
         [](Project& p) {
           const HeatTransfer h = p.modes[0].edges[0];
           p.modes[0].edges.push_back({h.to, h.from});
         },
         "",
         "reverse",
         {"reverse of heat transfer 1"}},
        {"band bound",
         [](Project& p) { p.modes[0].conditions.ambient_C.lo = -500; },
         "/modes/0/conditions/ambient_C/min",
         "out of range",
         {"ambient (°C), min", "-500", "-273.15"}},
        {"empty band",
         [](Project& p) {
           p.modes[0].conditions.battery_C = {30, 10};
         },
         "/modes/0/conditions/battery_C",
         "empty",
         {"battery", "30", "10"}},
        {"single-temperature band",
         [](Project& p) {
           p.modes[0].conditions.battery_C = {20, 20};
         },
         "/modes/0/conditions/battery_C",
         "single",
         {"battery", "20"}},
        {"cabin need and action",
         [](Project& p) {
           p.modes[0].conditions.cabin = CabinNeed::Cool;
           p.modes[0].conditions.cabinAction = ThermalAction::HeatActive;
         },
         "/modes/0/conditions/cabin_action",
         "contradicts",
         {"cabin action", "cool", "heat"}},
        {"charging while driving",
         [](Project& p) {
           p.modes[0].conditions.season = Season::Charging;
           p.modes[0].conditions.vehicle = VehicleState::Driving;
         },
         "/modes/0/conditions/vehicle",
         "charging-season",
         {"charging"}},
        {"heating action on a giver",
         [&](Project& p) {
           p.modes[0].edges = {edge(p, "BAT", "LCC")};
           p.modes[0].conditions.batteryAction = ThermalAction::HeatActive;
         },
         "/modes/0/conditions/battery_action",
         "only gives",
         {"BAT", "battery action"}},
        {"cooling action on a receiver",
         [&](Project& p) {
           p.modes[0].edges = {edge(p, "LCC", "BAT")};
           p.modes[0].conditions.batteryAction = ThermalAction::CoolActive;
         },
         "/modes/0/conditions/battery_action",
         "only receives",
         {"BAT", "battery action"}},
        {"action without its component",
         [&](Project& p) {
           p.modes[0].edges = {edge(p, "LCC", "CAB")};
           p.modes[0].conditions.drivetrainAction = ThermalAction::CoolActive;
         },
         "/modes/0/conditions/drivetrain_action",
         "takes part",
         {"drivetrain action", "drivetrain"}},
        {"group without a pump",
         [&](Project& p) { p.modes[0].edges = {edge(p, "CAB", "BAT")}; },
         "/modes/0/edges",
         "has no pumped component",
         {"CAB", "BAT"}},
        {"group without a hub",
         [&](Project& p) {
           p.modes[0].edges = {edge(p, "LCC", "CAB"), edge(p, "CAB", "BAT")};
         },
         "/modes/0/edges",
         "end of every one",
         {"LCC", "CAB", "BAT"}},
        {"repeated mode",
         [](Project& p) {
           Mode copy = p.modes[0];
           copy.number = 77;
           p.modes.push_back(copy);
         },
         "",
         "repeats",
         {"77", QString::number(defaultProject().modes[0].number)}},
        {"contradicting modes",
         [&](Project& p) {
           Mode copy = p.modes[0];
           copy.number = 78;
           copy.edges = {edge(p, "DT", "RAD2")};
           p.modes.push_back(copy);
         },
         "",
         "contradict",
         {"78", "°C"}},
        {"scenario without a name",
         [](Project& p) { p.scenarios[0].name.clear(); },
         "/scenarios/0/name",
         "without a name",
         {"Scenario 1"}},
        {"duplicate scenario",
         [](Project& p) { p.scenarios[1].name = p.scenarios[0].name; },
         "/scenarios/1/name",
         "duplicate",
         {QString::fromStdString(defaultProject().scenarios[0].name)}},
        {"undefined mode",
         [](Project& p) { p.scenarios[0].mode = 99; },
         "/scenarios/0/mode",
         "does not define",
         {"99", QString::fromStdString(defaultProject().scenarios[0].name)}},
        {"empty cycle",
         [](Project& p) { p.scenarios[0].cycle.clear(); },
         "/scenarios/0/cycle",
         "empty",
         {"drive cycle"}},
        {"unknown cycle",
         [](Project& p) { p.scenarios[0].cycle = "UDSS"; },
         "/scenarios/0/cycle",
         "unknown",
         {"UDSS", "UDDS"}},
        {"scenario range",
         [](Project& p) { p.scenarios[0].duration_s = 1e8; },
         "/scenarios/0/duration_s",
         "out of range",
         {"duration (s)", "100 000 000", "10 000 000"}},
        {"model parameter",
         [](Project& p) { p.parameters.vehicle.mass_kg = 0; },
         "/parameters/vehicle/mass_kg",
         "out of range",
         {"mass (kg)", "1 000 000"}},
        {"line cells",
         [](Project& p) { p.parameters.lines.cells = 0; },
         "/parameters/lines/cells",
         "out of range",
         {"cells", "0"}},
        {"charging order",
         [](Project& p) { p.parameters.charging.taper_soc = 0.1; },
         "/parameters/charging",
         "out of order",
         {"start state of charge <= taper state of charge"}},
        {"sequences",
         [](Project& p) { p.study.sequences = 0; },
         "/study/sequences",
         "out of range",
         {"sequences", "100 000 000"}},
        {"max states", [](Project& p) { p.study.maxStates = 0; }, "/study/max_states", "out of range", {"max states"}},
        {"threads",
         [](Project& p) { p.study.threads = 5000; },
         "/study/threads",
         "out of range",
         {"threads", "5000", "1024"}},
        {"screen", [](Project& p) { p.study.screen = -1; }, "/study/screen", "out of range", {"screen", "-1"}},
        {"time limit",
         [](Project& p) { p.study.timeLimit_s = -1; },
         "/study/time_limit_s",
         "negative",
         {"time limit (s)", "-1"}},
        {"samples",
         [](Project& p) { p.uncertainty.samples = -1; },
         "/uncertainty/samples",
         "out of range",
         {"Robust front, samples", "-1", "100 000"}},
        {"spread NaN",
         [&](Project& p) { p.uncertainty.spreads.ua = nan; },
         "/uncertainty/spreads/ua",
         "NaN",
         {"Robust front, spread of ua", "not a number"}},
        {"spread negative",
         [](Project& p) { p.uncertainty.spreads.pump_head = -0.1; },
         "/uncertainty/spreads/pump_head",
         "negative",
         {"pump head", "-0.1"}},
        {"spread 1 or more",
         [](Project& p) { p.uncertainty.spreads.mass = 1.5; },
         "/uncertainty/spreads/mass",
         "1 or more",
         {"mass", "1.5"}},
        {"unknown brush metric",
         [](Project& p) {
           p.brushes = {{"valvez", 0, 1}};
         },
         "/brushes/0/metric",
         "unknown",
         {"valvez", "valves"}},
        {"second brush",
         [](Project& p) {
           p.brushes = {{"valves", 0, 1}, {"valves", 2, 3}};
         },
         "/brushes/1/metric",
         "second",
         {"valves"}},
        {"empty brush",
         [](Project& p) {
           p.brushes = {{"valves", 3, 1}};
         },
         "/brushes/0",
         "empty",
         {"min", "max"}},
        {"objective without terms",
         [](Project& p) { p.objective = ObjectiveSpec{}; },
         "/objective/terms",
         "no terms",
         {"terms"}},
        {"unknown objective metric",
         [](Project& p) {
           p.objective = ObjectiveSpec{"", {{"energy_kwh", 1, {}}}, {}};
         },
         "/objective/terms/0/metric",
         "not a quantity",
         {"energy", "did you mean"}},
        {"second objective term",
         [](Project& p) {
           p.objective = ObjectiveSpec{"", {{"energy_kWh", 1, {}}, {"energy_kWh", 2, {}}}, {}};
         },
         "/objective/terms/1/metric",
         "second",
         {"energy (kWh)"}},
        {"objective weight",
         [](Project& p) {
           p.objective = ObjectiveSpec{"", {{"energy_kWh", -2, {}}}, {}};
         },
         "/objective/terms/0/weight",
         "positive weight",
         {"Objective, term 1, weight", "-2"}},
        {"objective reference",
         [](Project& p) {
           p.objective = ObjectiveSpec{"", {{"energy_kWh", 1, 0.0}}, {}};
         },
         "/objective/terms/0/reference",
         "not positive",
         {"reference", "0"}},
        {"objective scenario",
         [](Project& p) {
           p.objective = ObjectiveSpec{"", {{"energy_kWh", 1, {}}}, {"winter-storm"}};
         },
         "/objective/scenarios/0",
         "not in the project",
         {"winter-storm"}},
        {"objective scenario twice",
         [](Project& p) {
           const std::string s = p.scenarios.back().name;
           p.objective = ObjectiveSpec{"", {{"energy_kWh", 1, {}}}, {s, s}};
         },
         "/objective/scenarios/1",
         "twice",
         {"Objective, scenario 2", QString::fromStdString(defaultProject().scenarios.back().name)}},
    };
    QStringList failures;
    for (const BrokenRule& r : rules) {
      Project p = defaultProject();
      r.breakIt(p);
      const std::vector<Diagnostic> found = validateProject(p, "<unsaved project>");
      const Diagnostic* d = nullptr;
      for (const Diagnostic& x : found)
        if ((r.where.empty() || x.where == r.where) && x.message.find(r.messagePart) != std::string::npos) d = &x;
      if (!d) {
        failures << QString("%1: no diagnostic at %2 saying \"%3\"")
                        .arg(r.rule, QString::fromStdString(r.where), QString::fromStdString(r.messagePart));
        continue;
      }
      const QString line = problemLine(p, *d);
      if (const QString raw = firstRawWord(line); !raw.isEmpty())
        failures << QString("%1: \"%2\" in: %3").arg(r.rule, raw, line);
      for (const QString& word : r.mustSay)
        if (!line.contains(word, Qt::CaseInsensitive))
          failures << QString("%1: \"%2\" missing from: %3").arg(r.rule, word, line);
    }
    for (const QString& f : failures) qWarning().noquote() << f;  // the whole list, QVERIFY2 cuts its message
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
  }

  void diagnosticsAreSaidInTheUsersWords() {
    const Project p = defaultProject();
    const int number = p.modes[1].number;
    const Diagnostic noEdges{"<unsaved project>", "/modes/1/edges",
                             "mode " + std::to_string(number) + " has no heat transfers",
                             "add at least one {\"from\": ..., \"to\": ...} or remove the mode"};
    QCOMPARE(problemLine(p, noEdges), QString("Mode %1, heat transfers: Mode %1 has no heat transfers — add at least "
                                              "one heat transfer or remove the mode")
                                          .arg(number));
    const Diagnostic cold{"", "/scenarios/2/battery0_C", "\"battery0_C\" = -300 is out of range",
                          "use a value between -60 and 90"};
    QCOMPARE(problemLine(p, cold), QString("Scenario %1, initial battery (°C): Initial battery (°C) = -300 is out of "
                                           "range — use a value between -60 and 90")
                                       .arg(QString::fromStdString(p.scenarios[2].name)));
    const Diagnostic paper{"", "/study/sequences", "fewer sequences than the objective asks (Eq. 9)",
                           "see docs/method.md#enumeration or /modes/0"};
    const QString line = problemLine(p, paper);
    verifyInUserWords(line);
    QCOMPARE(line, QString("Study settings, sequences: Fewer sequences than the objective asks — see or mode %1")
                       .arg(p.modes[0].number));
    const Diagnostic edge{"", "/modes/0/edges/0", "duplicate", "remove it"};
    const HeatTransfer& h = p.modes[0].edges[0];
    QCOMPARE(placeInUserWords(p, edge.where),
             QString("Mode %1, heat transfer 1 (%2 → %3)")
                 .arg(p.modes[0].number)
                 .arg(QString::fromStdString(p.components[h.from].id), QString::fromStdString(p.components[h.to].id)));
    const ProblemTarget target = problemTarget(cold);
    QCOMPARE(target.area, ProblemTarget::Area::Scenario);
    QCOMPARE(target.index, 2);
    QCOMPARE(target.field, std::string("battery0_C"));
  }

  // The pumps of one group taken away with the mouse: the problem names the
  // mode and every component of the group, not "an entry".
  void aGroupWithoutAPumpIsNamedByItsComponents() {
    MainWindow w;
    w.setQuietErrors(true);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const Project& p = w.document()->project();
    const std::vector<ModeAnalysis> modes = analyzeModes(p);
    // The first group with a single pumped component: unticking it leaves none.
    int mode = -1;
    const Group* group = nullptr;
    for (std::size_t m = 0; m < modes.size() && !group; ++m)
      for (const Group& g : modes[m].groups) {
        int pumped = 0;
        for (int c : g.components) pumped += p.components[static_cast<std::size_t>(c)].pump ? 1 : 0;
        if (pumped == 1 && g.components.size() >= 2) {
          mode = static_cast<int>(m);
          group = &g;
          break;
        }
      }
    QVERIFY(group);
    const std::vector<int> members = group->components;
    int pumpedComponent = -1;
    for (int c : members)
      if (p.components[static_cast<std::size_t>(c)].pump) pumpedComponent = c;
    const int modeNumber = p.modes[static_cast<std::size_t>(mode)].number;
    w.tabs()->setCurrentIndex(MainWindow::ComponentsTab);
    QListWidget* list = w.componentEditor()->componentList();
    const QRect item = list->visualItemRect(list->item(pumpedComponent));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, item.center());
    QCOMPARE(list->currentRow(), pumpedComponent);
    QCheckBox* pump = w.componentEditor()->pumpCheck();
    QVERIFY(pump->isChecked());
    QTest::mouseClick(pump, Qt::LeftButton, Qt::NoModifier, QPoint(8, pump->height() / 2));
    QVERIFY(!w.document()->project().components[static_cast<std::size_t>(pumpedComponent)].pump);
    ProblemsPanel* panel = w.problemsPanel();
    QString line;
    for (int r = 0; r < panel->count() && line.isEmpty(); ++r)
      if (panel->item(r)->text().contains("has no pumped component") &&
          panel->item(r)->text().contains(QString("Mode %1").arg(modeNumber)))
        line = panel->item(r)->text();
    QVERIFY2(!line.isEmpty(), "no problem about the group without a pump");
    QVERIFY2(!line.contains("an entry"), qPrintable(line));
    for (int c : members)
      QVERIFY2(line.contains(QString::fromStdString(p.components[static_cast<std::size_t>(c)].id)), qPrintable(line));
    verifyInUserWords(line);
  }

  // "nan" and "inf" read as numbers; the cell refuses them and keeps its value.
  void aNonFiniteValueIsRefusedAtTheCell() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ScenariosTab);
    ScenarioTable* table = w.scenarioEditor()->fixedTable();
    const double before = w.document()->project().scenarios[2].battery0_C;
    for (const char* typed : {"nan", "inf", "-inf", "NaN"}) {
      test::typeIntoCell(table, 2, kBatteryColumn, typed);
      QCOMPARE(w.document()->project().scenarios[2].battery0_C, before);
      QTRY_COMPARE(table->item(2, kBatteryColumn)->text(), QString::number(before));
      QVERIFY(table->item(2, kBatteryColumn)->icon().isNull());
    }
    QVERIFY(w.document()->diagnostics().empty());
  }

  // Numbers the core writes with an exponent reach the user in engineers' notation.
  void numbersAreWrittenAsEngineersWriteThem() {
    QCOMPARE(numberInWords(1e7), QString("10 000 000"));
    QCOMPARE(numberInWords(1000), QString("1000"));
    QCOMPARE(numberInWords(12345.5), QString("12 345.5"));
    QCOMPARE(numberInWords(-250000), QString("-250 000"));
    QCOMPARE(numberInWords(1e-6), QString("0.000001"));
    QCOMPARE(numberInWords(2.5), QString("2.5"));
    const Project p = defaultProject();
    const Diagnostic range{"", "/study/sequences", "sequences = 0 is out of range", "use a value between 1 and 1e+07"};
    QCOMPARE(problemInUserWords(p, range), QString("Sequences = 0 is out of range — use a value between 1 and "
                                                   "10 000 000"));
  }

  void anInvalidCellIsMarkedOnTheCell() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ScenariosTab);
    ScenarioTable* table = w.scenarioEditor()->fixedTable();
    test::typeIntoCell(table, 2, kBatteryColumn, "-300");
    QCOMPARE(w.document()->project().scenarios[2].battery0_C, -300.0);
    QTableWidgetItem* cell = table->item(2, kBatteryColumn);
    QCOMPARE(cell->background().color(), ScenarioTable::invalidCellColour());
    QVERIFY(!cell->icon().isNull());
    QVERIFY2(cell->toolTip().contains("-300 is out of range"), qPrintable(cell->toolTip()));
    verifyInUserWords(cell->toolTip());
    // Only that cell: its neighbours in the row are not marked.
    for (int c : {0, kBatteryColumn - 1, kBatteryColumn + 1}) {
      QVERIFY(table->item(2, c)->icon().isNull());
      QCOMPARE(table->item(2, c)->background().style(), Qt::NoBrush);
    }
  }

  void theProblemPanelListsEveryProblemAndGoesToIt() {
    MainWindow w;
    w.setQuietErrors(true);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.problemsDock()->isHidden());  // the default project has none
    w.tabs()->setCurrentIndex(MainWindow::ScenariosTab);
    test::typeIntoCell(w.scenarioEditor()->fixedTable(), 2, kBatteryColumn, "-300");
    w.document()->edit("no heat transfers", [](Project& p) { p.modes[1].edges.clear(); });

    ProblemsPanel* panel = w.problemsPanel();
    QVERIFY(w.problemsDock()->isVisible());
    QCOMPARE(panel->count(), static_cast<int>(w.document()->diagnostics().size()));
    for (int r = 0; r < panel->count(); ++r) verifyInUserWords(panel->item(r)->text());

    const Project& p = w.document()->project();
    const int scenarioRow =
        rowStartingWith(panel, QString("Scenario %1").arg(QString::fromStdString(p.scenarios[2].name)));
    QVERIFY(scenarioRow >= 0);
    w.tabs()->setCurrentIndex(MainWindow::ModesTab);
    doubleClickRow(panel, scenarioRow);
    QCOMPARE(w.tabs()->currentIndex(), static_cast<int>(MainWindow::ScenariosTab));
    ScenarioTable* table = w.scenarioEditor()->fixedTable();
    QCOMPARE(table->currentRow(), table->rowOfScenario(2));
    QCOMPARE(table->currentColumn(), kBatteryColumn);

    const int modeRow = rowStartingWith(panel, QString("Mode %1, heat transfers").arg(p.modes[1].number));
    QVERIFY(modeRow >= 0);
    doubleClickRow(panel, modeRow);
    QCOMPARE(w.tabs()->currentIndex(), static_cast<int>(MainWindow::ModesTab));
    QCOMPARE(w.modeEditor()->currentMode(), 1);

    // Fixed again: the panel empties and hides.
    w.document()->edit("fixed", [](Project& q) { q = defaultProject(); });
    QVERIFY(w.problemsDock()->isHidden());
  }
};

QTEST_MAIN(ProblemsTest)
#include "test_ui_problems.moc"
