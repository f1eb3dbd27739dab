#include "ui/main/GuideDialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace tmsarch::ui {

GuideDialog::GuideDialog(QWidget* parent, const QString& section) : QDialog(parent), browser_(new QTextBrowser) {
  setWindowTitle(tr("tmsarch Guide"));
  browser_->setOpenExternalLinks(false);
  browser_->setHtml(guideHtml());
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(browser_, 1);
  layout->addWidget(buttons);
  setSizeGripEnabled(true);
  resize(760, 680);
  if (!section.isEmpty()) browser_->scrollToAnchor(section);
}

QString GuideDialog::guideHtml() {
  return tr(
      "<h2>What tmsarch does</h2>"
      "<p>It finds the coolant-loop architectures that can be switched, with valves, into every operating mode "
      "you define, places the fewest valves, checks each architecture, simulates it in your test scenarios and "
      "shows the trade-off between how complex it is and how well it performs.</p>"
      "<h3>The tabs</h3>"
      "<dl>"
      "<dt><b>Modes</b></dt><dd>The operating modes: for each, which component heats or cools which (drag from the "
      "heat source to the heat sink) and the conditions under which the mode is used.</dd>"
      "<dt><b>Components</b></dt><dd>The component library: each component's kind, pump and device parameters.</dd>"
      "<dt><b>Scenarios</b></dt><dd>The test scenarios: fixed tests hold one mode, dynamic tests let the "
      "controller pick modes; each has a drive cycle and initial temperatures.</dd>"
      "<dt><b>Study</b></dt><dd>How many mode sequences to sample, the seed, the objective the architectures "
      "are ranked by (below) and the progress of a running study (F5 runs it, Shift+F5 cancels).</dd>"
      "<dt><b>Results</b></dt><dd>Every architecture found, in the panels below. File &gt; Open Study "
      "Results shows a study computed by <code>tmsarch-cli study</code>.</dd>"
      "</dl>"
      "<h3><a name='objective'></a>The objective</h3>"
      "<p>In the Study tab: what the architectures are ranked by, lower is better. Choose a preset, or edit the "
      "terms one by one: each term is a quantity of the runs (energy, time to comfort, the pack's time outside its "
      "target…; the unit and which way is better are shown), with a weight and what it is divided by — the "
      "largest value over the architectures compared (as the paper's Eq. 9 does) or a fixed value you type in the "
      "quantity's unit. A quantity better lower adds to the objective, one better higher subtracts from it. "
      "<b>Add term</b> and <b>Remove term</b> change the list (one term at least stays). A weight or a fixed value "
      "must be a number above 0; anything else is refused and the term keeps its value. The preset list says "
      "<i>custom</i> when the terms are no preset; choosing a preset replaces the terms. Tick the scenarios the "
      "objective reads; none ticked means the dynamic scenarios (all of them when there is none). The line under "
      "the terms is the objective as it will be computed. Every change is one step of Ctrl+Z, and it is saved "
      "with the project.</p>"
      "<h3><a name='tuning'></a>Tuning the front</h3>"
      "<p>Every architecture is first ranked at the same control: each driving pump at its rated curve, the "
      "battery supply at the project's setpoints. Tick <b>Tune the front and the next ranks</b> in the Study tab "
      "and the study then gives each architecture on the front, and on the number of ranks after it you choose, "
      "its best control: the pump heads and supply setpoints the project's <code>tuning</code> section declares, "
      "each within its bounds, searched by the optimiser in at most <b>Evaluations per architecture</b> "
      "simulations of the objective scenarios. The objective keeps the nominal study's references, so tuned and "
      "nominal objectives compare, and a tuned architecture is never worse than its nominal. The checkbox is off, "
      "and says so, while the project declares no tunable quantity. The progress panel's <b>Tune</b> row counts "
      "the architectures tuned and names the last with its objective before and after.</p>"
      "<h3><a name='results'></a>The Results panels</h3>"
      "<p>Each panel can be dragged by its title to another place or onto another panel (they then share it as "
      "tabs), floated as a window of its own, maximised to the whole tab (the square button, or a double click on "
      "the title; again to restore) and closed. View &gt; Panels brings a closed one back, View &gt; Reset Layout "
      "puts them all where they started. The arrangement is kept for the next start. F1 in a panel opens its "
      "part of this guide.</p>"
      "<h4><a name='table'></a>Architectures</h4>"
      "<p>One row per architecture with its complexity counts and metrics; click a column to sort, type in the "
      "filter to narrow it. Click a row to select the architecture everywhere, Ctrl+click a second one to compare "
      "the two. The Pareto column says yes for an architecture on the Pareto front.</p>"
      "<h4><a name='drawing'></a>Drawing</h4>"
      "<p>The selected architecture as coolant lines between its components (boxes in their kind's colour), "
      "junctions (dots), pumps (circles with a triangle, beside their component) and valves (bow-ties, V1, V2…). "
      "Choose a mode to see it as the valves set it: each loop in its own colour (a loop keeps its colour in every "
      "mode, it is named by its driving pump), the driving pump filled with it, closed valves grey with their "
      "line dashed, idle components grey, open lines in no loop light grey, and every flowing line with an arrow "
      "the way it flows and its flow in L/min. The legend under the drawing says the same. <b>This mode "
      "only</b> leaves out what the mode closes. The wheel zooms about the cursor, a drag on the background pans, "
      "<b>Fit</b> (or 0) shows the whole drawing again; drag a component to move it (Reset layout forgets it). "
      "The valve schedule under it lists each valve open (o) or closed (x) in each mode.</p>"
      "<h4><a name='comparison'></a>Comparison</h4>"
      "<p>Two architectures side by side (Ctrl+click the second in the table or on the Pareto chart), both in the "
      "same mode; zooming or panning one does the same to the other. Under them, every quantity per scenario: "
      "the better value green, the worse red, which is better and why the model says so. Fold the table away "
      "(<b>Metric table</b>) or maximise the panel to see the drawings large.</p>"
      "<h4><a name='pareto'></a>Pareto Chart</h4>"
      "<p>Any two metrics with a better direction, one point per architecture; the Pareto front is joined by a "
      "step line. Click a point to select its architecture, Ctrl+click to compare. The bars on the robust front "
      "are the 5th to 95th percentile of the objective over the sampled parameter spreads. In a tuned study, "
      "while the vertical axis is the objective, each tuned architecture has a second marker, a triangle, at its "
      "tuned objective, joined to its nominal point by a short line (click it to select the architecture, hover "
      "it for both objectives and the gain); the dashed line is the front once tuned, and the banner above the "
      "chart names the architectures that entered or left the front because of tuning. The table then has the "
      "tuned objective and the gain (nominal minus tuned). The banner's <b>Details</b> unfolds how many "
      "architectures met each target. The wheel zooms, a drag pans, Fit shows every point again.</p>"
      "<h4><a name='metrics'></a>All Metrics</h4>"
      "<p>Every metric on an axis of its own, one line per architecture (the Pareto ones drawn over the rest). Drag up "
      "or "
      "down an axis to keep a range (its bounds are written under the axis), drag the range to move it, click "
      "the axis off it to clear it. The table, the Pareto chart, the comparison and the explanation then show the "
      "kept architectures only; File &gt; Export Brushed Selection writes them as CSV.</p>"
      "<h4><a name='explanation'></a>Why These</h4>"
      "<p>What the Pareto architectures (or the brushed ones) share: the rule of a shallow decision tree in "
      "words, how often it is right on architectures held out of its fit, and the features ranked by how much "
      "they tell the two sets apart.</p>"
      "<h4><a name='frontsteps'></a>Front Steps</h4>"
      "<p>What each step up the Pareto front buys: from one architecture on the front to the next more complex "
      "one, the valves and junctions it adds, how much lower (better) its performance objective is, and that gain "
      "per added part. A large gain per part is a step worth its parts; a small one says the simpler architecture "
      "does nearly as well. Click a step to select its more complex architecture in every panel.</p>"
      "<h4><a name='timeseries'></a>Time Series</h4>"
      "<p>The selected architecture's temperatures, powers and the mode in use over the scenario chosen; a "
      "compared architecture is drawn over it dashed. Choosing a fixed-mode scenario shows its mode in the "
      "drawing.</p>"
      "<h4><a name='discovery'></a>Discovery</h4>"
      "<p>How many distinct architectures the sampled mode sequences found, as their number grows, and the "
      "Chao1 estimate of how many the policy can reach (dashed; on the right axis when it is far above the "
      "curve). A curve that flattens well below the estimate means more sequences would still find new "
      "ones.</p>"
      "<h3>Abbreviations of the default project</h3>"
      "<table cellspacing='4'>"
      "<tr><td><b>LCC</b></td><td>liquid-cooled condenser: the heat pump's hot side, heats the coolant</td></tr>"
      "<tr><td><b>CHL</b></td><td>chiller: the heat pump's cold side, cools the coolant</td></tr>"
      "<tr><td><b>CAB</b></td><td>cabin heat exchanger</td></tr>"
      "<tr><td><b>BAT</b></td><td>battery cold plate</td></tr>"
      "<tr><td><b>DT</b></td><td>drivetrain (motor and inverter): a source of waste heat</td></tr>"
      "<tr><td><b>RAD</b></td><td>radiator (RAD1, RAD2): exchanges heat with the ambient air</td></tr>"
      "</table>"
      "<h3>Words used</h3>"
      "<dl>"
      "<dt><b>Mode</b></dt><dd>One way of running the thermal system, e.g. \"heat pump heats cabin and "
      "battery\": a set of heat transfers between components.</dd>"
      "<dt><b>Group</b></dt><dd>The components of a mode that share one coolant loop: heat moves between them "
      "through the coolant, so the architecture must connect them and keep them apart from the other groups.</dd>"
      "<dt><b>Driving pump</b></dt><dd>The pump that moves the coolant of a group; when several pumped "
      "components are in a group, the pump priority (Components tab) picks it.</dd>"
      "<dt><b>Complexity factor</b></dt><dd>Valves + T-junctions + cross-junctions: fewer is simpler and "
      "cheaper.</dd>"
      "<dt><b>Objective</b></dt><dd>What the architectures are ranked by, chosen in the Study tab: the paper's "
      "Eq. 9 adds energy use and time to cabin comfort, each divided by the worst architecture's; \"equal "
      "service\" also adds how far the pack stayed outside its target. Lower is better. The banner above the "
      "Pareto chart says how many architectures met each target.</dd>"
      "<dt><b>Target</b></dt><dd>Where a mode wants a component: a mode that heats the pack wants it at or above "
      "its band's upper edge, one that cools it at or below the lower edge; a warmer pack is better when the mode "
      "heats it.</dd>"
      "<dt><b>Pareto front</b></dt><dd>The architectures no other beats on both axes at once.</dd>"
      "</dl>"
      "<p>Every edit can be undone (Ctrl+Z). Results made before an edit are marked out of date.</p>");
}

QString versionText() {
  const QString version = QCoreApplication::applicationVersion();
  return QStringLiteral("tmsarch %1").arg(version.isEmpty() ? QStringLiteral(TMSARCH_VERSION) : version);
}

}  // namespace tmsarch::ui
