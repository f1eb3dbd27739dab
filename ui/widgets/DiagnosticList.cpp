#include "ui/widgets/DiagnosticList.h"

#include <QApplication>
#include <QFileInfo>
#include <QStyle>

#include "ui/widgets/UserWords.h"

namespace tmsarch::ui {

DiagnosticList::DiagnosticList(QWidget* parent) : QListWidget(parent) {
  setWordWrap(true);
  setMaximumHeight(90);
  setVisible(false);
}

void DiagnosticList::setDiagnostics(const std::vector<Diagnostic>& diagnostics, const Project* project) {
  clear();
  const QIcon icon = QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
  for (const auto& d : diagnostics) {
    if (project) {
      auto* item = new QListWidgetItem(icon, problemInUserWords(*project, d), this);
      item->setForeground(QColor(0xb0, 0x00, 0x20));
      item->setToolTip(placeInUserWords(*project, d.where));
      continue;
    }
    QString text = QString::fromStdString(d.message);
    if (showLocation_ && !d.file.empty())
      text = QStringLiteral("%1%2: %3")
                 .arg(QFileInfo(QString::fromStdString(d.file)).fileName(),
                      d.where.empty() ? QString() : QStringLiteral(", ") + QString::fromStdString(d.where), text);
    if (!d.fix.empty()) text += QStringLiteral(" — ") + QString::fromStdString(d.fix);
    auto* item = new QListWidgetItem(icon, text, this);
    item->setForeground(QColor(0xb0, 0x00, 0x20));
    item->setToolTip(QString::fromStdString(d.format()));
  }
  setVisible(!diagnostics.empty());
}

}  // namespace tmsarch::ui
