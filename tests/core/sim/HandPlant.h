#pragma once

#include <string>
#include <vector>

#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"

namespace tmsarch::testing {

// A hand-built plant of the default components that enables modes 1, 2 and
// 6 with eight valves:
//   LCC loop: LCC -> P:LCC -> J1 -> {CAB | Va BAT Vb} -> J2 -> LCC
//   DT loop:  d0 -> DT -> P:DT -> J5 -> Vc -> BAT -> Vd -> d0
//   CHL loop: J7 -> P:CHL -> CHL -> J8 -> {Ve RAD1 Vf | Vh DT ... Vg} -> J7
// Mode 1: Va Vb Ve Vf open; mode 2: Vc Vd Ve Vf open; mode 6: Vg Vh open.
inline PlantNetwork handPlant(const Project& p) {
  PlantNetwork plant;
  auto node = [&](const std::string& label, PlantNodeKind kind = PlantNodeKind::TJunction) {
    plant.nodes.push_back({kind, -1, label});
    return static_cast<int>(plant.nodes.size()) - 1;
  };
  auto element = [&](ElementKind kind, int from, int to, const std::string& label, int component = -1) {
    PlantElement e;
    e.kind = kind;
    e.from = from;
    e.to = to;
    e.component = component;
    e.label = label;
    e.length_m = kind == ElementKind::Line ? 1.0 : 0.0;
    e.fittingK = (kind == ElementKind::Line || kind == ElementKind::Valve) ? 1.0 : 0.0;
    plant.elements.push_back(e);
    return static_cast<int>(plant.elements.size()) - 1;
  };
  const int lcc = p.componentIndex("LCC"), chl = p.componentIndex("CHL"), cab = p.componentIndex("CAB"),
            bat = p.componentIndex("BAT"), dt = p.componentIndex("DT"), rad1 = p.componentIndex("RAD1");
  const int j1 = node("J1"), j2 = node("J2"), a1 = node("LCC.b", PlantNodeKind::Joint);
  const int c1 = node("CAB.a", PlantNodeKind::ComponentPort), c2 = node("CAB.b", PlantNodeKind::ComponentPort);
  const int b1 = node("BAT.a"), b2 = node("BAT.b");
  const int d0 = node("DT.a"), d1 = node("DT.b", PlantNodeKind::Joint), j5 = node("J5");
  const int j7 = node("J7"), h0 = node("CHL.a", PlantNodeKind::Joint), j8 = node("J8");
  const int r0 = node("RAD1.a", PlantNodeKind::ComponentPort), r1 = node("RAD1.b", PlantNodeKind::ComponentPort);

  element(ElementKind::Component, j2, a1, "LCC", lcc);
  const int pumpLcc = element(ElementKind::Pump, a1, j1, "P:LCC", lcc);
  element(ElementKind::Line, j1, c1, "L1");
  element(ElementKind::Component, c1, c2, "CAB", cab);
  element(ElementKind::Line, c2, j2, "L2");
  const int va = element(ElementKind::Valve, j1, b1, "Va");
  element(ElementKind::Component, b1, b2, "BAT", bat);
  const int vb = element(ElementKind::Valve, b2, j2, "Vb");
  element(ElementKind::Component, d0, d1, "DT", dt);
  const int pumpDt = element(ElementKind::Pump, d1, j5, "P:DT", dt);
  const int vc = element(ElementKind::Valve, j5, b1, "Vc");
  const int vd = element(ElementKind::Valve, b2, d0, "Vd");
  const int pumpChl = element(ElementKind::Pump, j7, h0, "P:CHL", chl);
  element(ElementKind::Component, h0, j8, "CHL", chl);
  const int ve = element(ElementKind::Valve, j8, r0, "Ve");
  element(ElementKind::Component, r0, r1, "RAD1", rad1);
  const int vf = element(ElementKind::Valve, r1, j7, "Vf");
  const int vg = element(ElementKind::Valve, j5, j7, "Vg");
  const int vh = element(ElementKind::Valve, j8, d0, "Vh");

  auto mode = [&](int number, std::vector<int> open, std::vector<int> pumps, std::vector<std::pair<int, int>> groups) {
    PlantMode m;
    m.mode = number;
    m.open.assign(plant.elements.size(), true);
    for (int v : {va, vb, vc, vd, ve, vf, vg, vh}) m.open[v] = false;
    for (int v : open) m.open[v] = true;
    m.activePumps = std::move(pumps);
    m.groupOfComponent.assign(p.components.size(), -1);
    for (auto [c, g] : groups) m.groupOfComponent[c] = g;
    plant.modes.push_back(m);
  };
  mode(1, {va, vb, ve, vf}, {pumpLcc, pumpChl}, {{lcc, 0}, {cab, 0}, {bat, 0}, {rad1, 1}, {chl, 1}});
  mode(2, {vc, vd, ve, vf}, {pumpLcc, pumpDt, pumpChl}, {{lcc, 0}, {cab, 0}, {dt, 1}, {bat, 1}, {rad1, 2}, {chl, 2}});
  mode(6, {vg, vh}, {pumpLcc, pumpChl}, {{lcc, 0}, {cab, 0}, {dt, 1}, {chl, 1}});
  return plant;
}

}  // namespace tmsarch::testing
