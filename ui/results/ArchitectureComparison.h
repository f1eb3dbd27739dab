#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "core/model/Project.h"
#include "core/study/Study.h"

namespace tmsarch::ui {

// Which way a quantity is better; None for quantities that explain a
// difference but are not a goal of their own (heat delivered).
enum class BetterWhen { Lower, Higher, None };
// Which of the two architectures a row favours.
enum class Favours { Neither, First, Second, Same };

// One line of the side-by-side comparison: a quantity of the two
// architectures in one scenario (or of the architecture itself), which one
// is better and, where the model gives one, the reason.
struct ComparisonRow {
  QString scenario;  // scenario name, or "architecture" for what is not run
  QString quantity;  // with its unit: "energy [kWh]"
  std::optional<double> first, second;
  QString firstText, secondText;  // as shown; equal texts count as equal
  BetterWhen betterWhen = BetterWhen::None;
  Favours favours = Favours::Neither;
  QString verdict;  // "arch-3 (lower is better)", "same", "" without a direction
  QString reason;   // why they differ, from the run's metrics; may be empty
};

// Every quantity the results hold for both architectures, architecture
// figures first, then per scenario in project order (docs/method.md#metrics).
// The values are the ones the study computed (ScenarioResult, StudyMetrics,
// ScenarioExplanation): nothing is recomputed here.
std::vector<ComparisonRow> compareArchitectures(const Project& project, const ArchitectureResult& first,
                                                const ArchitectureResult& second);

}  // namespace tmsarch::ui
