#include "ui/widgets/InputNote.h"

#include <QTimer>

namespace tmsarch::ui {

namespace {
constexpr int kShown_ms = 15000;  // long enough to read twice
}

InputNote::InputNote(QWidget* parent) : QLabel(parent), fade_(new QTimer(this)) {
  setWordWrap(true);
  setTextFormat(Qt::RichText);
  fade_->setSingleShot(true);
  connect(fade_, &QTimer::timeout, this, &InputNote::clearNote);
  hide();
}

void InputNote::refuse(const QString& text) {
  kind_ = Kind::Refused;
  showNote(tr("<b>Not changed:</b> %1").arg(text.toHtmlEscaped()),
           QStringLiteral("color: #8a1c1c; background: #fde0e0; padding: 3px;"));
}

void InputNote::removed(const QString& text) {
  kind_ = Kind::Removed;
  showNote(text.toHtmlEscaped(), QStringLiteral("background: #e8f0fa; padding: 3px;"));
}

void InputNote::clearNote() {
  kind_ = Kind::None;
  fade_->stop();
  clear();
  hide();
}

void InputNote::showNote(const QString& html, const QString& style) {
  setStyleSheet(style);
  setText(html);
  show();
  fade_->start(kShown_ms);
}

}  // namespace tmsarch::ui
