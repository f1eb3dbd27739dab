#include "valves/ValveSearch.h"

#include <algorithm>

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

  // Every violation of every mode under the current V and F.
  std::vector<ValveViolation> violations() const {
    std::vector<ValveViolation> all;
    for (std::size_t m = 0; m < problem_.modes.size(); ++m) {
      const auto open = openLines(problem_, static_cast<int>(m), valve_);
      std::vector<char> branchable(lineCount_, 0);
      for (std::size_t l = 0; l < lineCount_; ++l)
        branchable[l] = open[l] && !problem_.modes[m].preserved[l] && !fixedOpen_[l] && !valve_[l];
      auto found = modeViolations(project_, problem_, static_cast<int>(m), open, branchable);
      all.insert(all.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
    }
    return all;
  }

  bool solve(int budget) {
    ++nodes_;
    auto found = violations();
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
      ok = solve(budget - 1);
      if (ok) break;
      valve_[l] = 0;
      fixedOpen_[l] = 1;
      fixedHere.push_back(l);
    }
    for (int l : fixedHere) fixedOpen_[l] = 0;
    return ok;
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

ValveSearchResult findMinimumValves(const Project& project, const ValveProblem& problem) {
  ValveSearchResult result;
  ValveSearch search(project, problem);
  // With every line valved, only O_i stays open: if that fails, nothing helps.
  const std::vector<char> all(problem.lineA.size(), 1);
  const std::vector<char> none(problem.lineA.size(), 0);
  for (std::size_t m = 0; m < problem.modes.size(); ++m) {
    auto found =
        modeViolations(project, problem, static_cast<int>(m), openLines(problem, static_cast<int>(m), all), none);
    result.unavoidable.insert(result.unavoidable.end(), found.begin(), found.end());
  }
  if (!result.unavoidable.empty()) return result;
  for (int k = 0;; ++k) {
    if (search.solve(k)) break;
  }
  result.feasible = true;
  result.valves = search.valves();
  result.nodesVisited = search.nodes();
  return result;
}

}  // namespace tmsarch
