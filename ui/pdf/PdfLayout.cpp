#include "ui/pdf/PdfLayout.h"

#include <algorithm>
#include <numeric>

#include <QByteArray>
#include <QFontMetricsF>
#include <QPagedPaintDevice>
#include <QPainter>
#include <QSvgRenderer>

#include "ui/pdf/PdfFigure.h"

namespace tmsarch {
namespace {

const QColor kAccent(0x2c, 0xa0, 0x2c);
const QColor kHeaderFill(0xee, 0xf5, 0xee);
const QColor kShade(0xfa, 0xfa, 0xfa);
const QColor kRule(0xcc, 0xcc, 0xcc);

QFont font(double points, bool bold = false, bool italic = false) {
  QFont f("DejaVu Sans");
  f.setPointSizeF(points);
  f.setBold(bold);
  f.setItalic(italic);
  return f;
}

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

PdfLayout::PdfLayout(QPainter& painter, QPagedPaintDevice& device, QString footer)
    : painter_(painter), device_(device), footer_(std::move(footer)) {
  const double margin = pt(42);  // 15 mm
  content_ = QRectF(margin, margin, device_.width() - 2 * margin, device_.height() - 2 * margin - pt(14));
  y_ = content_.top();
}

double PdfLayout::pt(double points) const {
  return points * device_.logicalDpiY() / 72.0;
}

double PdfLayout::textHeight(const QString& text, const QFont& f, double width) const {
  QFontMetricsF metrics(f, &device_);
  return metrics.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text).height();
}

void PdfLayout::footer() {
  painter_.save();
  painter_.setFont(font(7.5));
  painter_.setPen(QColor(0x77, 0x77, 0x77));
  const QRectF band(content_.left(), content_.bottom() + pt(4), content_.width(), pt(12));
  painter_.drawLine(QPointF(band.left(), band.top()), QPointF(band.right(), band.top()));
  painter_.drawText(band, Qt::AlignLeft | Qt::AlignBottom, footer_);
  painter_.drawText(band, Qt::AlignRight | Qt::AlignBottom, QString("page %1").arg(page_));
  painter_.restore();
}

void PdfLayout::newPage() {
  footer();
  device_.newPage();
  ++page_;
  y_ = content_.top();
}

void PdfLayout::finish() {
  footer();
}

void PdfLayout::ensureSpace(double height) {
  if (y_ + height > content_.bottom() && !atPageTop()) newPage();
}

void PdfLayout::title(const QString& title, const QString& subtitle) {
  const QFont big = font(20, true);
  const double h = textHeight(title, big, content_.width());
  painter_.setFont(big);
  painter_.setPen(Qt::black);
  painter_.drawText(QRectF(content_.left(), y_, content_.width(), h), Qt::TextWordWrap, title);
  y_ += h + pt(4);
  if (!subtitle.isEmpty()) {
    const QFont small = font(9, false, true);
    const double sh = textHeight(subtitle, small, content_.width());
    painter_.setFont(small);
    painter_.setPen(QColor(0x66, 0x66, 0x66));
    painter_.drawText(QRectF(content_.left(), y_, content_.width(), sh), Qt::TextWordWrap, subtitle);
    y_ += sh;
  }
  y_ += pt(10);
}

void PdfLayout::sectionHeading(const QString& text) {
  const QFont f = font(15, true);
  const double h = textHeight(text, f, content_.width());
  ensureSpace(h + pt(40));
  painter_.setFont(f);
  painter_.setPen(Qt::black);
  painter_.drawText(QRectF(content_.left(), y_, content_.width(), h), Qt::TextWordWrap, text);
  y_ += h + pt(2);
  painter_.setPen(QPen(kAccent, pt(1.5)));
  painter_.drawLine(QPointF(content_.left(), y_), QPointF(content_.right(), y_));
  y_ += pt(8);
}

void PdfLayout::subheading(const QString& text) {
  const QFont f = font(10.5, true);
  const double h = textHeight(text, f, content_.width());
  ensureSpace(h + pt(40));  // keep a heading with what follows
  y_ += pt(4);
  painter_.setFont(f);
  painter_.setPen(Qt::black);
  painter_.drawText(QRectF(content_.left(), y_, content_.width(), h), Qt::TextWordWrap, text);
  y_ += h + pt(3);
}

void PdfLayout::paragraph(const QString& text) {
  const QFont f = font(9);
  const double h = textHeight(text, f, content_.width());
  ensureSpace(h);
  painter_.setFont(f);
  painter_.setPen(QColor(0x22, 0x22, 0x22));
  painter_.drawText(QRectF(content_.left(), y_, content_.width(), h), Qt::TextWordWrap, text);
  y_ += h + pt(6);
}

double PdfLayout::rowHeight(const std::vector<std::string>& cells, const std::vector<double>& widths,
                            const QFont& f) const {
  double h = 0;
  const double pad = pt(2.5);
  for (std::size_t c = 0; c < cells.size() && c < widths.size(); ++c)
    h = std::max(h, textHeight(q(cells[c]), f, widths[c] - 2 * pad));
  return h + 2 * pad;
}

void PdfLayout::tableRow(const std::vector<std::string>& cells, const std::vector<double>& widths, const QFont& f,
                         bool header, bool shade) {
  const double h = rowHeight(cells, widths, f);
  const double pad = pt(2.5);
  double x = content_.left();
  painter_.setFont(f);
  for (std::size_t c = 0; c < widths.size(); ++c) {
    const QRectF cell(x, y_, widths[c], h);
    if (header || shade) painter_.fillRect(cell, header ? kHeaderFill : kShade);
    painter_.setPen(QPen(kRule, pt(0.5)));
    painter_.drawRect(cell);
    const std::string text = c < cells.size() ? cells[c] : std::string();
    painter_.setPen(text == "closed" ? QColor(0xb0, 0, 0)
                    : text == "open" ? QColor(0, 0x70, 0)
                                     : QColor(0x22, 0x22, 0x22));
    painter_.drawText(cell.adjusted(pad, pad, -pad, -pad), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, q(text));
    x += widths[c];
  }
  y_ += h;
}

void PdfLayout::table(const ReportTable& t) {
  const std::size_t columns = t.header.size();
  if (columns == 0) return;
  std::vector<double> weights = t.columnWeights.size() == columns ? t.columnWeights : std::vector<double>(columns, 1.0);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<double> widths;
  for (double w : weights) widths.push_back(content_.width() * w / total);
  // Wide tables (valve schedules) use a smaller type so that cells stay legible.
  const double size = columns > 12 ? 5.5 : columns > 8 ? 6.5 : 7.5;
  const QFont bodyFont = font(size);
  const QFont headFont = font(size, true);

  ensureSpace(rowHeight(t.header, widths, headFont) + (t.rows.empty() ? 0 : rowHeight(t.rows[0], widths, bodyFont)));
  tableRow(t.header, widths, headFont, true, false);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double h = rowHeight(t.rows[r], widths, bodyFont);
    if (y_ + h > content_.bottom()) {
      newPage();
      tableRow(t.header, widths, headFont, true, false);
    }
    tableRow(t.rows[r], widths, bodyFont, false, r % 2 == 1);
  }
  y_ += pt(8);
}

void PdfLayout::figure(const ReportFigure& fig) {
  QSvgRenderer renderer(QByteArray::fromStdString(fig.svg));
  const QFont captionFont = font(8, false, true);
  const double captionHeight = textHeight(q(fig.caption), captionFont, content_.width());
  double w = content_.width();
  double h = w * 0.45;
  if (renderer.isValid()) {
    const QSizeF size =
        renderer.viewBoxF().size().isEmpty() ? QSizeF(renderer.defaultSize()) : renderer.viewBoxF().size();
    if (size.width() > 0 && size.height() > 0) h = w * size.height() / size.width();
  }
  // No chart takes more than 55 % of the page, so two share a page; an
  // architecture drawing leaves room for its valve schedule.
  const bool drawing = fig.id.rfind("fig-drawing-", 0) == 0;
  const double maxHeight = content_.height() * (drawing ? 0.42 : 0.55);
  if (h > maxHeight) {
    w *= maxHeight / h;
    h = maxHeight;
  }
  ensureSpace(h + captionHeight + pt(4));
  const QRectF target(content_.left() + (content_.width() - w) / 2, y_, w, h);
  if (!renderer.isValid() || !drawSvgFigure(painter_, device_, QByteArray::fromStdString(fig.svg), target)) {
    painter_.setPen(QColor(0xb0, 0, 0));
    painter_.setFont(font(9));
    painter_.drawRect(target);
    painter_.drawText(target, Qt::AlignCenter, "figure could not be drawn");
  }
  y_ += h + pt(3);
  painter_.setFont(captionFont);
  painter_.setPen(QColor(0x55, 0x55, 0x55));
  painter_.drawText(QRectF(content_.left(), y_, content_.width(), captionHeight), Qt::TextWordWrap, q(fig.caption));
  y_ += captionHeight + pt(10);
}

}  // namespace tmsarch
