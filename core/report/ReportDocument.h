#pragma once

#include <string>
#include <vector>

namespace tmsarch {

// A report as content, independent of its output format: the HTML writer
// (HtmlReport.h) and the PDF renderer (ui/pdf) lay out the same document.
struct ReportTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<double> columnWeights;  // relative widths; empty = equal
};

struct ReportFigure {
  std::string id;  // "fig-complexity"
  std::string svg;
  std::string caption;
};

struct ReportBlock {
  enum class Kind { Paragraph, Subheading, Table, Figure };
  Kind kind = Kind::Paragraph;
  std::string text;  // Paragraph, Subheading
  ReportTable table;
  ReportFigure figure;
};

struct ReportSection {
  std::string id;  // anchor: "setup", "pareto", "arch-004"
  std::string title;
  std::vector<ReportBlock> blocks;
};

struct ReportDocument {
  std::string title;
  std::string subtitle;
  std::vector<ReportSection> sections;  // each starts a new page in the PDF

  std::vector<const ReportFigure*> figures() const;
};

ReportBlock paragraph(std::string text);
ReportBlock subheading(std::string text);
ReportBlock tableBlock(ReportTable table);
ReportBlock figureBlock(std::string id, std::string svg, std::string caption);

}  // namespace tmsarch
