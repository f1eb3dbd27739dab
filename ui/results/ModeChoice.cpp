#include "ui/results/ModeChoice.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QObject>
#include <algorithm>

#include "core/model/Project.h"
#include "ui/widgets/ModelLabels.h"

namespace tmsarch::ui {

void fillModeChoice(QComboBox* box, const Project& project) {
  const QSignalBlocker block(box);
  const int keep = box->currentIndex();
  box->clear();
  box->addItem(QObject::tr("Architecture (valves and pumps)"), -1);
  int widest = 0;
  for (int m = 0; m < static_cast<int>(project.modes.size()); ++m) {
    const QString title = modeTitle(project.modes[static_cast<std::size_t>(m)]);
    box->addItem(title, m);
    box->setItemData(box->count() - 1, title, Qt::ToolTipRole);
    widest = std::max(widest, box->fontMetrics().horizontalAdvance(title));
  }
  // The list that drops down shows whole names even when the box is narrow.
  box->view()->setMinimumWidth(widest + 40);
  box->setCurrentIndex(keep >= 0 && keep < box->count() ? keep : 0);
}

}  // namespace tmsarch::ui
