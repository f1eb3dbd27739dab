#include "tests/core/valves/HandArchitectures.h"

#include "core/model/ProjectFile.h"
#include "core/valves/ArchitectureComplexity.h"

namespace tmsarch::testing {

Project modes1And3Project() {
  Project p = defaultProject();
  std::vector<Mode> kept;
  for (const Mode& m : p.modes)
    if (m.number == 1 || m.number == 3) kept.push_back(m);
  p.modes = kept;
  return p;
}

Architecture handArchitecture(const Project& p) {
  const int LCC = p.componentIndex("LCC"), CHL = p.componentIndex("CHL"), CAB = p.componentIndex("CAB"),
            BAT = p.componentIndex("BAT"), DT = p.componentIndex("DT"), RAD1 = p.componentIndex("RAD1"),
            RAD2 = p.componentIndex("RAD2");
  Architecture a;
  a.id = "hand-1";
  for (int c = 0; c < static_cast<int>(p.components.size()); ++c)
    a.nodes.push_back(ArchNode{ArchNode::Kind::Component, c});
  auto junction = [&] {
    a.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
    return static_cast<int>(a.nodes.size()) - 1;
  };
  const int JA = junction(), JB = junction(), JC = junction(), JD = junction(), JE = junction(), JF = junction();
  auto line = [&](int x, int y) { a.lines.push_back(ArchLine{x, y, false, 1.0}); };
  line(LCC, JA);    // 0
  line(LCC, JB);    // 1
  line(CAB, JB);    // 2
  line(CAB, JA);    // 3
  line(BAT, JC);    // 4
  line(BAT, JD);    // 5
  line(JC, JB);     // 6
  line(JD, JA);     // 7
  line(JC, JE);     // 8
  line(JD, JF);     // 9
  line(RAD2, JE);   // 10
  line(RAD2, JF);   // 11
  line(DT, JE);     // 12
  line(DT, JF);     // 13
  line(RAD1, CHL);  // 14
  line(CHL, RAD1);  // 15

  ModeRouting m1;
  m1.mode = 1;
  m1.groups.push_back(GroupRouting{{LCC, CAB, BAT}, LCC, {0, 1, 2, 3, 4, 5, 6, 7}});
  m1.groups.push_back(GroupRouting{{CHL, RAD1}, CHL, {14, 15}});
  ModeRouting m3;
  m3.mode = 3;
  m3.groups.push_back(GroupRouting{{BAT, DT, RAD2}, RAD2, {4, 5, 8, 9, 10, 11, 12, 13}});
  m3.groups.push_back(GroupRouting{{LCC, CAB}, LCC, {0, 1, 2, 3}});
  m3.groups.push_back(GroupRouting{{CHL, RAD1}, CHL, {14, 15}});
  a.modes = {m1, m3};
  return a;
}

Architecture handArchitectureWithValves(const Project& p) {
  Architecture a = handArchitecture(p);
  for (int l : {6, 7, 8, 9}) a.lines[l].valve = true;
  a.modes[0].closedValves = {8, 9};
  a.modes[1].closedValves = {6, 7};
  a.complexity = architectureComplexity(p, a);
  return a;
}

}  // namespace tmsarch::testing
