#pragma once

#include <QByteArray>
#include <QColor>
#include <QRectF>
#include <QString>
#include <QTransform>
#include <vector>

class QPainter;
class QPaintDevice;

namespace tmsarch {

// One <text> element of an SVG figure, in the figure's user units.
struct SvgTextItem {
  QString text;
  QPointF at;            // x, y of the element (the baseline's anchor point)
  QTransform transform;  // the element's and its groups' transforms, user units to viewBox
  double size = 16;      // font-size in user units
  bool bold = false;
  bool italic = false;
  QString anchor;  // "start", "middle" or "end"
  QColor fill = Qt::black;
};

// An SVG figure with its text taken out: `shapes` is the SVG without any
// <text> element, `texts` what they said and where.
struct SvgFigureParts {
  QByteArray shapes;
  std::vector<SvgTextItem> texts;
  int shapeElements = 0;  // circles, lines, paths, polygons, rects... left in `shapes`
};

SvgFigureParts splitSvgText(const QByteArray& svg);

// Charts with more marks than this draw their marks as an image at
// kFigureRasterDpi, the resolution the report is laid out at (their text
// stays text): 10 000 architectures times 14 scenarios would otherwise be
// 140 000 vector marks, some 10 MB, per chart. Qt writes the image as a
// JPEG, 100-250 KB a chart whatever the number of architectures.
constexpr int kFigureRasterAbove = 6000;
constexpr double kFigureRasterDpi = 200;

// Draws the figure into `target` (device pixels of the painter's device).
// Qt's SVG renderer draws every text as glyph outlines plus an outline stroke
// (about 3 KB a label in the PDF, and not searchable); the text is drawn here
// with QPainter instead, as PDF text in the embedded font. Returns false when
// the SVG does not parse.
bool drawSvgFigure(QPainter& painter, QPaintDevice& device, const QByteArray& svg, const QRectF& target);

}  // namespace tmsarch
