#include "ui/results/ResultsBanner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace tmsarch::ui {

ResultsBanner::ResultsBanner(QWidget* parent)
    : QFrame(parent), label_(new QLabel), runAgain_(new QPushButton(tr("Run again"))) {
  setFrameShape(QFrame::StyledPanel);
  setAutoFillBackground(true);
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  runAgain_->setToolTip(tr("Run the study on the project as it is now (F5)"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->addWidget(label_, 1);
  layout->addWidget(runAgain_);
  connect(runAgain_, &QPushButton::clicked, this, &ResultsBanner::runAgainRequested);
  hideBanner();
}

void ResultsBanner::showLoaded(const QString& text) {
  state_ = State::Loaded;
  setStyleSheet(QStringLiteral("ResultsBanner { background: #e8f0fa; }"));
  label_->setText(text);
  runAgain_->hide();
  show();
}

void ResultsBanner::showOutOfDate(const QString& detail) {
  state_ = State::OutOfDate;
  setStyleSheet(QStringLiteral("ResultsBanner { background: #fff3cd; }"));
  label_->setText(tr("<b>Results are out of date — Run again</b>: %1").arg(detail.toHtmlEscaped()));
  runAgain_->show();
  show();
}

void ResultsBanner::hideBanner() {
  state_ = State::Hidden;
  hide();
}

QString ResultsBanner::text() const {
  return label_->text();
}

}  // namespace tmsarch::ui
