#include "core/valves/ValveSearch.h"

#include <algorithm>
#include <bit>

#include "core/valves/HittingSet.h"

namespace tmsarch {
namespace {

class ValveSearch {
 public:
  ValveSearch(const Project& project, const ValveProblem& problem)
      : project_(project),
        problem_(problem),
        lineCount_(problem.lineA.size()),
        valve_(lineCount_, 0),
        fixedOpen_(lineCount_, 0) {}

  // Every violation of the modes not yet `satisfied` under the current V and
  // F; marks the modes found without violation. A mode satisfied by V stays
  // satisfied by every superset (feasibility is monotone per mode), so a
  // search node only rechecks the modes its parent found violated.
  std::vector<ValveViolation> violations(std::vector<char>& satisfied) const {
    std::vector<ValveViolation> all;
    std::vector<char> branchable(lineCount_, 0);
    for (std::size_t m = 0; m < problem_.modes.size(); ++m) {
      if (satisfied[m]) continue;
      const auto open = openLines(problem_, static_cast<int>(m), valve_);
      for (std::size_t l = 0; l < lineCount_; ++l)
        branchable[l] = open[l] && !problem_.modes[m].preserved[l] && !fixedOpen_[l] && !valve_[l];
      auto found = modeViolations(project_, problem_, static_cast<int>(m), open, branchable, false);
      if (found.empty()) satisfied[m] = 1;
      all.insert(all.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
    }
    return all;
  }

  bool solve(int budget) { return solve(budget, std::vector<char>(problem_.modes.size(), 0)); }

  bool solve(int budget, std::vector<char> satisfied) {
    ++nodes_;
    auto found = violations(satisfied);
    if (found.empty()) return true;
    if (budget == 0) return false;
    std::sort(found.begin(), found.end(), [](const ValveViolation& x, const ValveViolation& y) {
      return x.branchable.size() < y.branchable.size();
    });
    if (found.front().branchable.empty()) return false;
    if (disjointPacking(found) > budget) return false;

    const std::vector<int> branch = found.front().branchable;
    std::vector<int> fixedHere;
    bool ok = false;
    for (int l : branch) {
      valve_[l] = 1;
      ok = solve(budget - 1, satisfied);
      if (ok) break;
      valve_[l] = 0;
      fixedOpen_[l] = 1;
      fixedHere.push_back(l);
    }
    for (int l : fixedHere) fixedOpen_[l] = 0;
    return ok;
  }

  int rootLowerBound() const {
    std::vector<char> satisfied(problem_.modes.size(), 0);
    auto found = violations(satisfied);
    std::sort(found.begin(), found.end(), [](const ValveViolation& x, const ValveViolation& y) {
      return x.branchable.size() < y.branchable.size();
    });
    return disjointPacking(found);
  }

  std::vector<int> valves() const {
    std::vector<int> out;
    for (std::size_t l = 0; l < lineCount_; ++l)
      if (valve_[l]) out.push_back(static_cast<int>(l));
    return out;
  }
  std::int64_t nodes() const { return nodes_; }

 private:
  // Greedy: witnesses in increasing size that share no line with those taken.
  int disjointPacking(const std::vector<ValveViolation>& sorted) const {
    std::vector<char> used(lineCount_, 0);
    int count = 0;
    for (const auto& v : sorted) {
      bool disjoint = std::none_of(v.branchable.begin(), v.branchable.end(), [&](int l) { return used[l]; });
      if (!disjoint) continue;
      for (int l : v.branchable) used[l] = 1;
      ++count;
    }
    return count;
  }

  const Project& project_;
  const ValveProblem& problem_;
  std::size_t lineCount_;
  std::vector<char> valve_;
  std::vector<char> fixedOpen_;
  std::int64_t nodes_ = 0;
};

}  // namespace

std::vector<char> openLines(const ValveProblem& problem, int mode, const std::vector<char>& valves) {
  std::vector<char> open(problem.lineA.size(), 1);
  for (std::size_t l = 0; l < open.size(); ++l) open[l] = !valves[l] || problem.modes[mode].preserved[l];
  return open;
}

bool isFeasibleValveSet(const Project& project, const ValveProblem& problem, const std::vector<char>& valves) {
  const std::vector<char> none(problem.lineA.size(), 0);
  for (std::size_t m = 0; m < problem.modes.size(); ++m)
    if (!modeViolations(project, problem, static_cast<int>(m), openLines(problem, static_cast<int>(m), valves), none)
             .empty())
      return false;
  return true;
}

namespace {

using Mask = HittingSet::Mask;

std::vector<char> toVector(Mask mask, std::size_t lines) {
  std::vector<char> v(lines, 0);
  for (std::size_t l = 0; l < lines; ++l) v[l] = (mask >> l) & 1u;
  return v;
}

// The witnesses of every violation under valve set `valves`, smallest first.
std::vector<Mask> witnessMasks(const Project& project, const ValveProblem& problem, Mask valves) {
  const std::size_t lines = problem.lineA.size();
  const std::vector<char> valveVector = toVector(valves, lines);
  std::vector<Mask> out;
  std::vector<char> branchable(lines, 0);
  for (std::size_t m = 0; m < problem.modes.size(); ++m) {
    const auto open = openLines(problem, static_cast<int>(m), valveVector);
    for (std::size_t l = 0; l < lines; ++l) branchable[l] = open[l] && !problem.modes[m].preserved[l];
    for (const auto& v : modeViolations(project, problem, static_cast<int>(m), open, branchable, false)) {
      Mask mask = 0;
      for (int l : v.branchable) mask |= Mask{1} << l;
      out.push_back(mask);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](Mask x, Mask y) { return std::popcount(x) < std::popcount(y); });
  return out;
}

std::vector<int> linesOf(Mask mask) {
  std::vector<int> lines;
  for (int l = 0; l < 64; ++l)
    if ((mask >> l) & 1u) lines.push_back(l);
  return lines;
}

void implicitHittingSet(const Project& project, const ValveProblem& problem, ValveSearchResult& result) {
  const std::size_t lines = problem.lineA.size();
  HittingSet witnesses;
  Mask best = lines == 64 ? ~Mask{0} : (Mask{1} << lines) - 1;  // every line valved: feasible (checked)
  int lower = 0;
  for (;;) {
    bool found = false;
    const Mask h = witnesses.minimum(lower, &found);
    lower = std::popcount(h);
    if (lower >= std::popcount(best)) break;
    ++result.feasibilityChecks;
    auto violated = witnessMasks(project, problem, h);
    if (violated.empty()) {
      best = h;
      break;
    }
    Mask greedy = h;
    while (!violated.empty()) {
      for (Mask w : violated) witnesses.add(w);
      greedy |= violated.front() & (~violated.front() + 1);
      ++result.feasibilityChecks;
      violated = witnessMasks(project, problem, greedy);
    }
    if (std::popcount(greedy) < std::popcount(best)) best = greedy;
  }
  result.valves = linesOf(best);
  result.nodesVisited = witnesses.nodesVisited();
}

}  // namespace

ValveSearchResult findMinimumValves(const Project& project, const ValveProblem& problem, ValveSearchMethod method) {
  ValveSearchResult result;
  // With every line valved, only O_i stays open: if that fails, nothing helps.
  const std::vector<char> all(problem.lineA.size(), 1);
  const std::vector<char> none(problem.lineA.size(), 0);
  for (std::size_t m = 0; m < problem.modes.size(); ++m) {
    auto found =
        modeViolations(project, problem, static_cast<int>(m), openLines(problem, static_cast<int>(m), all), none);
    result.unavoidable.insert(result.unavoidable.end(), found.begin(), found.end());
  }
  if (!result.unavoidable.empty()) return result;
  result.feasible = true;
  if (method == ValveSearchMethod::Automatic)
    method =
        problem.lineA.size() <= 64 ? ValveSearchMethod::ImplicitHittingSet : ValveSearchMethod::WitnessBranchAndBound;
  if (method == ValveSearchMethod::ImplicitHittingSet && problem.lineA.size() <= 64) {
    implicitHittingSet(project, problem, result);
    return result;
  }
  ValveSearch search(project, problem);
  // Deepening starts at the root's packing bound: no smaller set can exist.
  result.rootLowerBound = search.rootLowerBound();
  for (int k = result.rootLowerBound;; ++k) {
    if (search.solve(k)) break;
  }
  result.valves = search.valves();
  result.nodesVisited = search.nodes();
  return result;
}

}  // namespace tmsarch
