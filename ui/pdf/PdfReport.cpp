#include "ui/pdf/PdfReport.h"

#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"
#include "ui/pdf/PdfLayout.h"

namespace tmsarch {
namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

[[noreturn]] void cannotWrite(const std::string& path, const std::string& why) {
  throw InputError(
      Diagnostic{path, "", "cannot write the PDF report: " + why, "choose an output directory you can write to"});
}

// Qt's PDF writer does not report a failed write (a full disk): a finished
// PDF ends with its %%EOF trailer, so check the file for it.
void checkComplete(const std::string& temporary, const std::string& path) {
  std::ifstream in(temporary, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  std::string tail(static_cast<std::size_t>(std::min<std::streamoff>(size, 64)), '\0');
  if (size > 0) {
    in.seekg(size - static_cast<std::streamoff>(tail.size()));
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  }
  if (tail.find("%%EOF") != std::string::npos) return;
  std::error_code ec;
  std::filesystem::remove(temporary, ec);
  struct statvfs disk {};
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const bool full = ::statvfs(folder.empty() ? "." : folder.c_str(), &disk) == 0 && disk.f_bavail == 0;
  cannotWrite(
      path, std::string("the file was cut short: ") + (full ? systemReason(ENOSPC) : std::string("the write failed")));
}

}  // namespace

PdfReportInfo renderPdfReport(const ReportDocument& doc, const std::string& path, const ProgressCallback& progress) {
  const std::string temporary = path + ".tmp";
  PdfReportInfo info;
  // One step per block (figures take most of the time) and one for moving
  // the finished file into place.
  std::int64_t total = 1, done = 0;
  for (const ReportSection& section : doc.sections) total += static_cast<std::int64_t>(section.blocks.size());
  auto step = [&](const std::string& detail) {
    ++done;
    if (progress) progress({"report", done, total, detail});
  };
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
        step(section.title);
      }
    }
    layout.finish();
    info.pages = layout.page();
    if (!painter.end()) cannotWrite(path, "writing failed");
  }
  checkComplete(temporary, path);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    cannotWrite(path, "the finished file could not be moved into place");
  }
  step(path);
  return info;
}

}  // namespace tmsarch
