#include "ui/components/ComponentLibraryEdits.h"

#include <algorithm>

namespace tmsarch::ui {

int addComponent(Project& project, ComponentKind kind) {
  // Ids and names must both be unique (reports tell components apart by name).
  auto nameTaken = [&](const std::string& name) {
    for (const auto& c : project.components)
      if (c.name == name) return true;
    return false;
  };
  int n = 1;
  while (project.componentIndex("NEW" + std::to_string(n)) >= 0 || nameTaken("new component " + std::to_string(n))) ++n;
  Component c;
  c.id = "NEW" + std::to_string(n);
  c.name = "new component " + std::to_string(n);
  c.kind = kind;
  project.components.push_back(c);
  return static_cast<int>(project.components.size()) - 1;
}

void removeComponent(Project& project, int index) {
  if (index < 0 || index >= static_cast<int>(project.components.size())) return;
  const std::string id = project.components[index].id;
  for (auto& mode : project.modes) {
    auto& edges = mode.edges;
    edges.erase(std::remove_if(edges.begin(), edges.end(),
                               [index](const HeatTransfer& e) { return e.from == index || e.to == index; }),
                edges.end());
    for (auto& e : edges) {
      if (e.from > index) --e.from;
      if (e.to > index) --e.to;
    }
  }
  auto& prio = project.pumpPriority;
  prio.erase(std::remove(prio.begin(), prio.end(), id), prio.end());
  project.components.erase(project.components.begin() + index);
}

void renameComponent(Project& project, int index, const std::string& id) {
  if (index < 0 || index >= static_cast<int>(project.components.size())) return;
  std::string& old = project.components[index].id;
  std::replace(project.pumpPriority.begin(), project.pumpPriority.end(), old, id);
  old = id;
}

void setComponentPump(Project& project, int index, bool hasPump) {
  if (index < 0 || index >= static_cast<int>(project.components.size())) return;
  Component& c = project.components[index];
  auto& prio = project.pumpPriority;
  if (hasPump && !c.pump) {
    c.pump = PumpSpec{};
    if (std::find(prio.begin(), prio.end(), c.id) == prio.end()) prio.push_back(c.id);
  } else if (!hasPump && c.pump) {
    c.pump.reset();
    prio.erase(std::remove(prio.begin(), prio.end(), c.id), prio.end());
  }
}

}  // namespace tmsarch::ui
