#include "ui/main/ReportExport.h"

#include <QDateTime>
#include <exception>

#include "core/model/Diagnostic.h"
#include "ui/study/StudyResults.h"

#include "core/model/AtomicFile.h"
#include "core/plant/ArchitectureDot.h"
#include "core/report/HtmlReport.h"
#include "core/report/StudyReport.h"
#include "ui/pdf/PdfReport.h"

namespace tmsarch::ui {

bool writeReport(const StudyResults& results, const QString& path, QString* error, const TaskProgress& progress) {
  const StudyResult* study = results.finalResult();
  if (!study) {
    *error = QObject::tr("The study has not finished.");
    return false;
  }
  StudyReportOptions options;
  options.drawArchitecture = [](const Project& p, const Architecture& a) { return architectureToSvg(p, a); };
  options.generatedAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  try {
    const ReportDocument doc = buildStudyReport(results.project(), *study, options);
    auto report = [&](std::int64_t done, std::int64_t total) {
      if (progress) progress(done, total);
    };
    if (path.endsWith(QLatin1String(".html"), Qt::CaseInsensitive) ||
        path.endsWith(QLatin1String(".htm"), Qt::CaseInsensitive)) {
      report(1, 2);
      writeFileAtomically(path.toStdString(), renderHtmlReport(doc));
      report(2, 2);
    } else {
      // The PDF's steps after the document's one.
      renderPdfReport(doc, path.toStdString(), [&](const ProgressReport& r) { report(1 + r.done, 1 + r.total); });
    }
  } catch (const InputError& e) {
    *error = QString::fromStdString(formatDiagnostics(e.diagnostics()));
    return false;
  } catch (const std::exception& e) {
    *error = QString::fromUtf8(e.what());
    return false;
  }
  return true;
}

}  // namespace tmsarch::ui
