#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch::ui {

// File → Export Architecture…: the formats of `tmsarch-cli export`
// (study/ArchitectureExport.h), picked by the file name's extension.
// One architecture goes to `path` itself (a drawing of mode `modeIndex`, or
// the architecture alone for -1; GraphML and CSV hold every mode); several go
// beside it as "<stem>-<architecture id>.<ext>". Files are written
// atomically; false with the reason in `error`.
bool exportArchitectureFiles(const Project& project, const std::vector<Architecture>& archs, int modeIndex,
                             const QString& path, QStringList* written, QString* error);

// Puts the drawing of `arch` in mode `modeIndex` (-1: the architecture
// alone), rendered as for the export, on the clipboard: SVG as
// image/svg+xml (and as text), PNG as an image. False with the reason in
// `error`.
bool copyArchitectureDrawing(const Project& project, const Architecture& arch, int modeIndex, bool png, QString* error);

// The dialog's filter list ("SVG drawing (*.svg);;…").
QString architectureExportFilters();

}  // namespace tmsarch::ui
