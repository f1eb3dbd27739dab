#include "core/valves/MultiwayValves.h"

#include <algorithm>
#include <optional>

#include "core/valves/ValveProblem.h"

namespace tmsarch {
namespace {

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Per mode and line: open (1) or closed by its valve (0).
std::vector<std::vector<char>> lineStates(const Architecture& arch) {
  std::vector<std::vector<char>> open(arch.modes.size(), std::vector<char>(arch.lines.size(), 1));
  for (std::size_t m = 0; m < arch.modes.size(); ++m)
    for (int l : arch.modes[m].closedValves)
      if (l >= 0 && l < static_cast<int>(arch.lines.size()) && arch.lines[l].valve) open[m][l] = 0;
  return open;
}

// The junction's distinct incident lines, or empty when a line loops back to it.
std::vector<int> junctionLines(const Architecture& arch, int junction) {
  std::vector<int> lines;
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a == junction && line.b == junction) return {};
    if (line.a == junction || line.b == junction) lines.push_back(static_cast<int>(l));
  }
  return lines;
}

std::optional<MultiwayValve> threeWayAt(const Architecture& arch, int junction, const std::vector<int>& lines,
                                        const std::vector<std::vector<char>>& open) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const int x = lines[i], y = lines[j];
      if (!arch.lines[x].valve || !arch.lines[y].valve) continue;
      bool fits = std::none_of(open.begin(), open.end(), [&](const auto& state) { return !state[x] && !state[y]; });
      if (!fits) continue;
      MultiwayValve v;
      v.type = MultiwayValve::Type::ThreeWay;
      v.junction = junction;
      v.lines = {x, y};
      v.common = {lines[3 - i - j]};
      return v;
    }
  return std::nullopt;
}

// Moves the lines of the second pair from `junction` to a new junction node.
void splitJunction(Architecture& arch, int junction, const std::vector<int>& secondPair) {
  const int twin = static_cast<int>(arch.nodes.size());
  arch.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
  for (int l : secondPair) {
    ArchLine& line = arch.lines[l];
    if (line.a == junction)
      line.a = twin;
    else
      line.b = twin;
  }
}

class FourWayChecker {
 public:
  FourWayChecker(const Project& project, const Architecture& arch, std::vector<std::vector<char>> open)
      : project_(project), modeArch_(arch.modes.size(), arch), open_(std::move(open)) {}

  std::optional<MultiwayValve> tryAt(int junction, const std::vector<int>& lines) {
    MultiwayValve v;
    v.type = MultiwayValve::Type::FourWay;
    v.junction = junction;
    v.lines = lines;
    std::vector<Architecture> nextArch;
    for (std::size_t m = 0; m < modeArch_.size(); ++m) {
      std::vector<int> openHere;
      for (int l : lines)
        if (open_[m][l]) openHere.push_back(l);
      if (openHere.size() > 2) return std::nullopt;
      bool found = false;
      for (int k = 1; k < 4 && !found; ++k) {
        std::vector<int> first = {lines[0], lines[k]}, second;
        for (int l : lines)
          if (!contains(first, l)) second.push_back(l);
        auto inside = [&](const std::vector<int>& pair) {
          return std::all_of(openHere.begin(), openHere.end(), [&](int l) { return contains(pair, l); });
        };
        if (!inside(first) && !inside(second)) continue;
        Architecture split = modeArch_[m];
        splitJunction(split, junction, second);
        std::vector<char> state = open_[m];
        for (int l : lines) state[l] = 1;
        const ValveProblem problem = makeValveProblem(project_, split);
        const std::vector<char> none(state.size(), 0);
        if (!modeViolations(project_, problem, static_cast<int>(m), state, none).empty()) continue;
        found = true;
        v.partnerOfFirst.push_back(lines[k]);
        nextArch.push_back(std::move(split));
      }
      if (!found) return std::nullopt;
    }
    modeArch_ = std::move(nextArch);
    for (auto& state : open_)
      for (int l : lines) state[l] = 1;
    return v;
  }

 private:
  const Project& project_;
  std::vector<Architecture> modeArch_;  // per mode: the graph with the accepted rotary valves split
  std::vector<std::vector<char>> open_;
};

}  // namespace

MultiwayConsolidation consolidateMultiwayValves(const Project& project, const Architecture& arch) {
  MultiwayConsolidation out;
  const auto open = lineStates(arch);
  FourWayChecker fourWay(project, arch, open);
  std::vector<char> absorbed(arch.lines.size(), 0);
  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    if (arch.nodes[n].kind != ArchNode::Kind::Junction) continue;
    const int junction = static_cast<int>(n);
    const std::vector<int> lines = junctionLines(arch, junction);
    std::optional<MultiwayValve> v;
    if (lines.size() == 3) {
      v = threeWayAt(arch, junction, lines, open);
    } else if (lines.size() == 4 &&
               std::all_of(lines.begin(), lines.end(), [&](int l) { return arch.lines[l].valve; })) {
      v = fourWay.tryAt(junction, lines);
    }
    if (!v) continue;
    for (int l : v->lines) absorbed[l] = 1;
    (v->type == MultiwayValve::Type::ThreeWay ? out.threeWay : out.fourWay) += 1;
    out.valves.push_back(std::move(*v));
  }
  for (std::size_t l = 0; l < arch.lines.size(); ++l)
    if (arch.lines[l].valve && !absorbed[l]) ++out.inlineAfterMerge;
  return out;
}

}  // namespace tmsarch
