#include "core/report/ReportDocument.h"

namespace tmsarch {

std::vector<const ReportFigure*> ReportDocument::figures() const {
  std::vector<const ReportFigure*> out;
  for (const ReportSection& s : sections)
    for (const ReportBlock& b : s.blocks)
      if (b.kind == ReportBlock::Kind::Figure) out.push_back(&b.figure);
  return out;
}

ReportBlock paragraph(std::string text) {
  ReportBlock b;
  b.kind = ReportBlock::Kind::Paragraph;
  b.text = std::move(text);
  return b;
}

ReportBlock subheading(std::string text) {
  ReportBlock b;
  b.kind = ReportBlock::Kind::Subheading;
  b.text = std::move(text);
  return b;
}

ReportBlock tableBlock(ReportTable table) {
  ReportBlock b;
  b.kind = ReportBlock::Kind::Table;
  b.table = std::move(table);
  return b;
}

ReportBlock figureBlock(std::string id, std::string svg, std::string caption) {
  ReportBlock b;
  b.kind = ReportBlock::Kind::Figure;
  b.figure = {std::move(id), std::move(svg), std::move(caption)};
  return b;
}

}  // namespace tmsarch
