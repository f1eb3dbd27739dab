#pragma once

#include <string>

#include "core/model/Project.h"

namespace tmsarch::ui {

// Library edits that must keep the rest of the project consistent: modes
// refer to components by index and the pump priority by id.

// Appends a new component with a fresh id ("NEW1", "NEW2", ...); returns its index.
int addComponent(Project& project, ComponentKind kind);
// Removes component `index`, its heat transfers in every mode and its pump
// priority entry; later components' indices in the modes shift down by one.
void removeComponent(Project& project, int index);
// Renames a component, carrying the pump priority entry along.
void renameComponent(Project& project, int index, const std::string& id);
// Gives a component a default pump (appended to the priority list) or takes
// it away (removed from the list).
void setComponentPump(Project& project, int index, bool hasPump);

}  // namespace tmsarch::ui
