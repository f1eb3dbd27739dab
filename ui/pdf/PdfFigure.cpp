#include "ui/pdf/PdfFigure.h"

#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPaintDevice>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

namespace tmsarch {
namespace {

// The presentation attributes a <text> takes from its groups.
struct Inherited {
  QTransform transform;
  QString fill = QStringLiteral("black");
  QString fontSize = QStringLiteral("16");
  QString fontWeight;
  QString fontStyle;
  QString anchor = QStringLiteral("start");
};

std::vector<double> numbers(const QString& list) {
  static const QRegularExpression separator(QStringLiteral("[\\s,]+"));
  std::vector<double> out;
  for (const QString& n : list.split(separator, Qt::SkipEmptyParts)) out.push_back(n.toDouble());
  return out;
}

// An SVG transform list ("scale(1 1) rotate(-60 75 348) translate(4 526)")
// as one QTransform; the last transform of the list applies first.
QTransform parseTransform(const QString& list) {
  static const QRegularExpression item(QStringLiteral(R"((matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\))"));
  QTransform result;
  for (auto it = item.globalMatch(list); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    const QString kind = m.captured(1);
    const std::vector<double> v = numbers(m.captured(2));
    auto at = [&](std::size_t i, double otherwise) { return i < v.size() ? v[i] : otherwise; };
    QTransform t;
    if (kind == QLatin1String("matrix") && v.size() == 6)
      t = QTransform(v[0], v[1], v[2], v[3], v[4], v[5]);
    else if (kind == QLatin1String("translate"))
      t = QTransform::fromTranslate(at(0, 0), at(1, 0));
    else if (kind == QLatin1String("scale"))
      t = QTransform::fromScale(at(0, 1), at(1, at(0, 1)));
    else if (kind == QLatin1String("rotate"))
      t.translate(at(1, 0), at(2, 0)).rotate(at(0, 0)).translate(-at(1, 0), -at(2, 0));
    else if (kind == QLatin1String("skewX"))
      t.shear(std::tan(at(0, 0) * M_PI / 180), 0);
    else if (kind == QLatin1String("skewY"))
      t.shear(0, std::tan(at(0, 0) * M_PI / 180));
    result = t * result;
  }
  return result;
}

QColor parseColor(const QString& fill) {
  const QColor c = QColor::fromString(fill.trimmed());
  return c.isValid() ? c : QColor(Qt::black);
}

bool isShape(QStringView name) {
  static const char* const shapes[] = {"circle", "ellipse", "line", "polyline", "polygon", "path", "rect"};
  for (const char* s : shapes)
    if (name == QLatin1String(s)) return true;
  return false;
}

Inherited inherit(const Inherited& parent, const QXmlStreamAttributes& a) {
  Inherited own = parent;
  if (a.hasAttribute(QStringLiteral("transform")))
    own.transform = parseTransform(a.value(QStringLiteral("transform")).toString()) * parent.transform;
  auto take = [&](const char* name, QString& into) {
    const QString key = QLatin1String(name);
    if (a.hasAttribute(key)) into = a.value(key).toString();
  };
  take("fill", own.fill);
  take("font-size", own.fontSize);
  take("font-weight", own.fontWeight);
  take("font-style", own.fontStyle);
  take("text-anchor", own.anchor);
  return own;
}

}  // namespace

SvgFigureParts splitSvgText(const QByteArray& svg) {
  SvgFigureParts parts;
  QXmlStreamReader in(svg);
  in.setNamespaceProcessing(false);  // xmlns and xlink:title are copied as plain attributes
  QXmlStreamWriter out(&parts.shapes);
  std::vector<Inherited> stack{Inherited{}};
  while (!in.atEnd()) {
    switch (in.readNext()) {
      case QXmlStreamReader::StartDocument: out.writeStartDocument(); break;
      case QXmlStreamReader::EndDocument: out.writeEndDocument(); break;
      case QXmlStreamReader::DTD: out.writeDTD(in.text().toString()); break;
      case QXmlStreamReader::StartElement: {
        const Inherited own = inherit(stack.back(), in.attributes());
        if (in.qualifiedName() == QLatin1String("text")) {
          SvgTextItem t;
          const QXmlStreamAttributes a = in.attributes();
          t.at = QPointF(a.value(QStringLiteral("x")).toDouble(), a.value(QStringLiteral("y")).toDouble());
          t.transform = own.transform;
          t.size = QString(own.fontSize).remove(QStringLiteral("px")).toDouble();
          t.bold = own.fontWeight == QLatin1String("bold") || own.fontWeight.toInt() >= 600;
          t.italic = own.fontStyle == QLatin1String("italic") || own.fontStyle == QLatin1String("oblique");
          t.anchor = own.anchor;
          // A text without a fill is drawn in black; fill="none" is not drawn.
          const bool drawn = own.fill != QLatin1String("none");
          t.fill = parseColor(own.fill);
          // SVG collapses the white space of a text (xml:space is not used here).
          t.text = in.readElementText(QXmlStreamReader::IncludeChildElements).simplified();
          if (drawn && !t.text.isEmpty() && t.size > 0) parts.texts.push_back(t);
          break;
        }
        parts.shapeElements += isShape(in.qualifiedName());
        stack.push_back(own);
        out.writeStartElement(in.qualifiedName().toString());
        out.writeAttributes(in.attributes());
        break;
      }
      case QXmlStreamReader::EndElement:
        if (stack.size() > 1) stack.pop_back();
        out.writeEndElement();
        break;
      case QXmlStreamReader::Characters:
        if (in.isCDATA())
          out.writeCDATA(in.text().toString());
        else
          out.writeCharacters(in.text().toString());
        break;
      case QXmlStreamReader::EntityReference: out.writeEntityReference(in.name().toString()); break;
      default: break;  // comments and processing instructions are not drawn
    }
  }
  if (in.hasError()) parts.shapes.clear();
  return parts;
}

bool drawSvgFigure(QPainter& painter, QPaintDevice& device, const QByteArray& svg, const QRectF& target) {
  const SvgFigureParts parts = splitSvgText(svg);
  QSvgRenderer renderer(parts.shapes);
  if (!renderer.isValid()) return false;
  const QRectF box =
      renderer.viewBoxF().isEmpty() ? QRectF(QPointF(0, 0), QSizeF(renderer.defaultSize())) : renderer.viewBoxF();
  if (box.isEmpty()) return false;

  if (parts.shapeElements > kFigureRasterAbove) {
    // Marks as an image at a print resolution: the chart's file size stays
    // the same however many architectures it shows.
    const double scale = kFigureRasterDpi / device.logicalDpiX();
    QImage image((target.size() * scale).toSize(), QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter raster(&image);
    raster.setRenderHint(QPainter::Antialiasing);
    renderer.render(&raster);
    raster.end();
    painter.drawImage(target, image);
  } else {
    renderer.render(&painter, target);
  }

  // User units to device pixels, as QSvgRenderer maps the view box to target.
  const QTransform view = QTransform::fromTranslate(-box.x(), -box.y()) *
                          QTransform::fromScale(target.width() / box.width(), target.height() / box.height()) *
                          QTransform::fromTranslate(target.x(), target.y());
  for (const SvgTextItem& t : parts.texts) {
    QFont f(QStringLiteral("DejaVu Sans"));
    // Under the view transform one user unit is one pixel of the device
    // before scaling: font-size is in those pixels.
    f.setPointSizeF(t.size * 72.0 / device.logicalDpiY());
    f.setBold(t.bold);
    f.setItalic(t.italic);
    const QFontMetricsF metrics(f, &device);
    const double width = metrics.horizontalAdvance(t.text);
    double x = t.at.x();
    if (t.anchor == QLatin1String("middle")) x -= width / 2;
    if (t.anchor == QLatin1String("end")) x -= width;
    painter.save();
    painter.setWorldTransform(t.transform * view, true);
    painter.setFont(f);
    painter.setPen(t.fill);
    painter.drawText(QPointF(x, t.at.y()), t.text);
    painter.restore();
  }
  return true;
}

}  // namespace tmsarch
