#include "report/PdfReport.h"

#include <filesystem>
#include <system_error>

#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "model/Diagnostic.h"
#include "report/PdfLayout.h"

namespace tmsarch {
namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

[[noreturn]] void cannotWrite(const std::string& path, const std::string& why) {
  throw InputError(
      Diagnostic{path, "", "cannot write the PDF report: " + why, "choose an output directory you can write to"});
}

}  // namespace

PdfReportInfo renderPdfReport(const ReportDocument& doc, const std::string& path) {
  const std::string temporary = path + ".tmp";
  PdfReportInfo info;
  {
    QPdfWriter writer(q(temporary));
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(200);
    writer.setTitle(q(doc.title));
    writer.setCreator("tmsarch");
    QPainter painter;
    if (!painter.begin(&writer)) cannotWrite(path, "the file could not be opened");
    painter.setRenderHint(QPainter::Antialiasing);
    PdfLayout layout(painter, writer, q(doc.title));
    layout.title(q(doc.title), q(doc.subtitle));
    for (std::size_t s = 0; s < doc.sections.size(); ++s) {
      const ReportSection& section = doc.sections[s];
      if (s > 0) layout.newPage();
      info.sectionFirstPage.push_back(layout.page());
      layout.sectionHeading(q(section.title));
      for (const ReportBlock& b : section.blocks) {
        switch (b.kind) {
          case ReportBlock::Kind::Paragraph: layout.paragraph(q(b.text)); break;
          case ReportBlock::Kind::Subheading: layout.subheading(q(b.text)); break;
          case ReportBlock::Kind::Table: layout.table(b.table); break;
          case ReportBlock::Kind::Figure: layout.figure(b.figure); break;
        }
      }
    }
    layout.finish();
    info.pages = layout.page();
    if (!painter.end()) cannotWrite(path, "writing failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    cannotWrite(path, "the finished file could not be moved into place");
  }
  return info;
}

}  // namespace tmsarch
