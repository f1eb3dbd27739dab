#include "core/report/TuningReport.h"

#include <cmath>

#include "core/report/FixedDecimals.h"

namespace tmsarch {
namespace {

std::string idList(const std::vector<std::string>& ids) {
  std::string text;
  for (const std::string& id : ids) text += (text.empty() ? "" : ", ") + id;
  return text.empty() ? "none" : text;
}

std::string summaryText(const StudyResult& study) {
  const TuningSummary& t = study.tuning;
  std::string quantities;
  for (const TunableQuantity& q : t.settings.quantities)
    quantities += (quantities.empty() ? "" : ", ") + tunableLabel(q) + " in [" + fixedDecimals(q.lower, 2) + ", " +
                  fixedDecimals(q.upper, 2) + "]";
  return "The Pareto front and the " + std::to_string(t.settings.ranksBeyondFront) + " ranks after it (" +
         std::to_string(t.candidates) +
         " architectures) each minimised the objective, with the nominal study's references held fixed, over " +
         quantities + ", with BOBYQA from the nominal values in at most " + std::to_string(t.settings.budget) +
         " evaluations each (" + std::to_string(t.simulations) +
         " simulations in all). A tuned architecture is never worse than its nominal. Entered the front by tuning: " +
         idList(t.entered) + "; left it: " + idList(t.left) + ".";
}

}  // namespace

ReportTable tuningTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"architecture", "factor", "nominal j", "tuned j", "gain", "evaluations", "nominal front", "tuned front"};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.tuning) continue;
    const ArchitectureTuning& a = *r.tuning;
    const bool ok = a.error.empty();
    const double share =
        a.nominalObjective != 0 ? (a.nominalObjective - a.tunedObjective) / std::abs(a.nominalObjective) : 0;
    t.rows.push_back(
        {r.arch.id, std::to_string(r.arch.complexity.factor), ok ? fixedDecimals(a.nominalObjective, 4) : "-",
         ok ? fixedDecimals(a.tunedObjective, 4) : "-",
         ok ? fixedDecimals(a.nominalObjective - a.tunedObjective, 4) + " (" + fixedDecimals(100 * share, 1) + " %)"
            : a.error,
         std::to_string(a.evaluations), r.pareto ? "yes" : "no", r.tunedPareto ? "yes" : "no"});
  }
  return t;
}

ReportSection tuningSection(const StudyResult& study) {
  ReportSection section{"tuning", "Tuned control", {}};
  section.blocks.push_back(paragraph(summaryText(study)));
  section.blocks.push_back(tableBlock(tuningTable(study)));
  return section;
}

}  // namespace tmsarch
