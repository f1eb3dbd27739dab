#pragma once

#include "core/report/ReportDocument.h"
#include "core/study/FrontExplanation.h"

namespace tmsarch {

// The report section "Explaining the front" (docs/method.md#explaining-the-front):
// the plain-words summary, the tree's rules with the rows they hold for, and
// the features ranked by permutation importance with each one's best single test.
ReportSection frontExplanationSection(const FrontExplanation& e, std::size_t rankedFeatures = 10);

// Rule, rows of the set and of the others it holds for.
ReportTable setRulesTable(const FrontExplanation& e);
// Rank, feature, best single test, its balanced accuracy, permutation importance.
ReportTable featureRankingTable(const FrontExplanation& e, std::size_t rows);

}  // namespace tmsarch
