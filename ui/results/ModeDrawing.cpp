#include "ui/results/ModeDrawing.h"

#include <QObject>
#include <exception>

#include "core/hydraulics/LineFlows.h"

namespace tmsarch::ui {

ModeDrawing computeModeDrawing(const Project& project, const Architecture& arch, int modeIndex, bool modeOnly) {
  ModeDrawing d;
  try {
    ArchitectureView view;
    view.modeIndex = modeIndex;
    view.modeOnly = modeOnly && modeIndex >= 0;
    d.layout = layoutArchitecture(project, arch, view);
  } catch (const std::exception& e) {
    d.error = QObject::tr("no layout: %1").arg(QString::fromUtf8(e.what()));
    return d;
  }
  if (modeIndex < 0) return d;
  const LineFlows flows = lineFlowsInMode(project, arch, modeIndex);
  if (!flows.ok) {
    d.error = QObject::tr("no flows: %1").arg(QString::fromStdString(flows.error));
    return d;
  }
  d.flows_Lpm = flows.flow_Lpm;
  return d;
}

}  // namespace tmsarch::ui
