#include "core/report/RobustFrontReport.h"

#include <algorithm>

#include "core/report/FixedDecimals.h"

namespace tmsarch {
namespace {

std::string percent(double share) {
  return fixedDecimals(100 * share, 0) + " %";
}

std::string optionalDecimals(const std::optional<double>& v) {
  return v ? fixedDecimals(*v, 3) : "-";
}

// Candidates on the front in at least one sample: most often first, then id.
std::vector<const ArchitectureResult*> everOnFront(const StudyResult& study) {
  std::vector<const ArchitectureResult*> out;
  for (const ArchitectureResult& r : study.architectures)
    if (r.robustness && r.robustness->onFront > 0) out.push_back(&r);
  std::stable_sort(out.begin(), out.end(), [](const ArchitectureResult* a, const ArchitectureResult* b) {
    if (a->robustness->onFront != b->robustness->onFront) return a->robustness->onFront > b->robustness->onFront;
    return a->arch.id < b->arch.id;
  });
  return out;
}

std::string spreadsText(const ParameterSpreads& s) {
  return "UAs +-" + percent(s.ua) + ", vehicle and pack mass +-" + percent(s.mass) + ", heat capacities +-" +
         percent(s.heat_capacity) + ", pump heads +-" + percent(s.pump_head) + ", heat-pump efficiency +-" +
         percent(s.heat_pump_efficiency);
}

std::string summaryText(const StudyResult& study) {
  int candidates = 0, always = 0;
  for (const ArchitectureResult& r : study.architectures)
    if (r.robustness) {
      ++candidates;
      always += r.robustness->onFront == r.robustness->samples;
    }
  const auto ever = everOnFront(study);
  const int n = study.uncertainty.samples;
  std::string text = "The uncertain parameters were drawn " + std::to_string(n) + " times (seed " +
                     std::to_string(study.uncertainty.seed) + "; " + spreadsText(study.uncertainty.spreads) +
                     ", each uniformly within its band), and the objective scenarios of the " +
                     std::to_string(candidates) +
                     " candidates were simulated again with every draw, the same draw for all of them. ";
  if (ever.empty()) return text + "No architecture had an objective in any draw.";
  text += std::to_string(ever.size()) + " architectures were on the front in at least one draw and " +
          std::to_string(always) + " in every draw. ";
  const ArchitectureResult& top = *ever.front();
  text += "The most robust, " + top.arch.id + ", was on the front in " + std::to_string(top.robustness->onFront) +
          " of " + std::to_string(n) +
          " draws. P(Pareto) is the share of draws in which an architecture was on the front; an architecture not "
          "listed was never on it. The objective (lower is better) is compared within each draw, so its spread "
          "shows how much the draws moved an architecture against the others.";
  return text;
}

}  // namespace

ReportTable robustFrontTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"architecture", "factor", "nominal front", "P(Pareto)", "mean j", "std j", "p5 j", "p95 j"};
  for (const ArchitectureResult* r : everOnFront(study)) {
    const Robustness& b = *r->robustness;
    t.rows.push_back({r->arch.id, std::to_string(r->arch.complexity.factor), r->pareto ? "yes" : "no",
                      fixedDecimals(b.probability, 2), optionalDecimals(b.mean), optionalDecimals(b.stdDev),
                      optionalDecimals(b.p5), optionalDecimals(b.p95)});
  }
  return t;
}

ReportSection robustFrontSection(const StudyResult& study) {
  ReportSection section{"robust", "Robust front", {}};
  section.blocks.push_back(paragraph(summaryText(study)));
  section.blocks.push_back(tableBlock(robustFrontTable(study)));
  return section;
}

}  // namespace tmsarch
