#include "ui/study/ObjectiveWords.h"

#include "core/study/ScenarioQuantities.h"
#include "ui/document/ProjectDocument.h"
#include "ui/widgets/UserWords.h"

namespace tmsarch::ui {
namespace {

QString text(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

}  // namespace

QString termQuantityWords(std::string_view key) {
  const ScenarioQuantity* q = findScenarioQuantity(key);
  if (!q) return text(key);
  return q->unit.empty() ? text(q->words) : QStringLiteral("%1 [%2]").arg(text(q->words), text(q->unit));
}

QString termUnit(std::string_view key) {
  const ScenarioQuantity* q = findScenarioQuantity(key);
  return q ? text(q->unit) : QString();
}

bool termIsBetterHigher(std::string_view key) {
  const ScenarioQuantity* q = findScenarioQuantity(key);
  // A term's quantity has the same direction in every scenario (fixedSense),
  // so any scenario tells it.
  return q && q->fixedSense && q->sense(Project{}, Scenario{}) == MetricSense::Maximise;
}

QString objectiveFormulaText(const ObjectiveSpec& spec) {
  QString out;
  for (std::size_t i = 0; i < spec.terms.size(); ++i) {
    const ObjectiveTerm& t = spec.terms[i];
    const bool minus = termIsBetterHigher(t.metric);
    if (i > 0)
      out += minus ? QStringLiteral(" − ") : QStringLiteral(" + ");
    else if (minus)
      out += QStringLiteral("−");
    if (t.weight != 1) out += numberInWords(t.weight) + QStringLiteral(" × ");
    out += QString::fromStdString(t.metric) + QLatin1Char('/') +
           (t.reference ? numberInWords(*t.reference) : QStringLiteral("max"));
  }
  return out;
}

std::string presetOfTerms(const std::vector<ObjectiveTerm>& terms) {
  for (std::string_view name : objectivePresetNames())
    if (const std::optional<ObjectiveSpec> preset = objectivePreset(name); preset && preset->terms == terms)
      return std::string(name);
  return {};
}

void editObjective(ProjectDocument* document, const QString& description,
                   const std::function<void(ObjectiveSpec&)>& change) {
  document->edit(description, [&](Project& p) {
    const ObjectiveSpec before = objectiveOf(p);
    ObjectiveSpec spec = before;
    change(spec);
    spec.preset = presetOfTerms(spec.terms);
    if (spec == before) return;
    p.objective = std::move(spec);
  });
}

}  // namespace tmsarch::ui
