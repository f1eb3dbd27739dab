#pragma once

#include <QString>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/ObjectiveSpec.h"

namespace tmsarch::ui {

class ProjectDocument;

// The objective's terms as the Study tab shows them, from the one table of
// scenario quantities (core/study/ScenarioQuantities): words and unit, and
// the better direction that decides whether the term adds or subtracts
// (docs/method.md#objective).

// "energy [kWh]"; the key itself for a quantity the table does not know.
QString termQuantityWords(std::string_view key);
// "kWh"; empty for a count or a ratio.
QString termUnit(std::string_view key);
// A term of a quantity better higher is subtracted.
bool termIsBetterHigher(std::string_view key);
// "energy_kWh/max + 2 × t_heat_s/max − mean_cop/3.5": every term with its
// sign, weight and divisor, numbers in engineers' notation.
QString objectiveFormulaText(const ObjectiveSpec& spec);
// The preset whose terms these are, empty when they are no preset's.
std::string presetOfTerms(const std::vector<ObjectiveTerm>& terms);

// One undoable edit of the project's objective: `change` gets the objective
// in force (Eq. 9 for a project that states none) and the preset follows the
// terms, so that a report never names a preset whose terms were changed. An
// edit that changes nothing records nothing, and leaves a project that states
// no objective stating none.
void editObjective(ProjectDocument* document, const QString& description,
                   const std::function<void(ObjectiveSpec&)>& change);

}  // namespace tmsarch::ui
