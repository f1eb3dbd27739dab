#pragma once

#include <QFont>
#include <QRectF>
#include <QString>

#include "core/report/ReportDocument.h"

class QPainter;
class QPagedPaintDevice;

namespace tmsarch {

// Top-to-bottom flow layout on the pages of a paged device: each draw call
// places its block below the previous one and starts a new page when the
// block does not fit. Units are device pixels.
class PdfLayout {
 public:
  PdfLayout(QPainter& painter, QPagedPaintDevice& device, QString footer);

  void newPage();
  int page() const { return page_; }
  bool atPageTop() const { return y_ <= content_.top() + 0.5; }

  void title(const QString& title, const QString& subtitle);
  void sectionHeading(const QString& text);
  void subheading(const QString& text);
  void paragraph(const QString& text);
  void table(const ReportTable& table);
  void figure(const ReportFigure& figure);
  void finish();  // footer of the last page

 private:
  double pt(double points) const;  // points to device pixels
  double textHeight(const QString& text, const QFont& font, double width) const;
  void ensureSpace(double height);
  void footer();
  void tableRow(const std::vector<std::string>& cells, const std::vector<double>& widths, const QFont& font,
                bool header, bool shade);
  double rowHeight(const std::vector<std::string>& cells, const std::vector<double>& widths, const QFont& font) const;

  QPainter& painter_;
  QPagedPaintDevice& device_;
  QString footer_;
  QRectF content_;
  double y_ = 0;
  int page_ = 1;
};

}  // namespace tmsarch
