#include "core/report/HtmlReport.h"

#include "core/report/SvgChart.h"

namespace tmsarch {
namespace {

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;margin:2em auto;max-width:1000px;color:#222;line-height:1.4}
h1{font-size:1.6em;margin-bottom:0}h2{border-bottom:2px solid #2ca02c;padding-bottom:.2em;margin-top:2em}
h3{font-size:1.05em;margin-top:1.4em}.subtitle{color:#666;margin-top:.2em}
table{border-collapse:collapse;font-size:.85em;margin:.6em 0}th,td{border:1px solid #ccc;padding:.2em .5em;text-align:left}
th{background:#eef5ee}tr:nth-child(even) td{background:#fafafa}
figure{margin:1.2em 0}figure svg{width:100%;height:auto;border:1px solid #eee}figcaption{font-size:.85em;color:#555}
nav ol{columns:2}td.closed{color:#b00;font-weight:bold}td.open{color:#070})";

void appendTable(std::string& out, const ReportTable& t) {
  out += "<table>\n<tr>";
  for (const auto& h : t.header) out += "<th>" + escapeXml(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const auto& cell : row) {
      const char* cls = cell == "closed" ? " class=\"closed\"" : cell == "open" ? " class=\"open\"" : "";
      out += std::string("<td") + cls + ">" + escapeXml(cell) + "</td>";
    }
    out += "</tr>\n";
  }
  out += "</table>\n";
}

// Drops the XML prolog if a drawing carries one; inline SVG must not.
std::string inlineSvg(const std::string& svg) {
  auto start = svg.find("<svg");
  return start == std::string::npos ? svg : svg.substr(start);
}

}  // namespace

std::string renderHtmlReport(const ReportDocument& doc) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    escapeXml(doc.title) + "</title>\n<style>\n" + kStyle + "\n</style>\n</head>\n<body>\n";
  out += "<h1>" + escapeXml(doc.title) + "</h1>\n";
  if (!doc.subtitle.empty()) out += "<p class=\"subtitle\">" + escapeXml(doc.subtitle) + "</p>\n";
  out += "<nav><ol>\n";
  for (const auto& s : doc.sections) out += "<li><a href=\"#" + s.id + "\">" + escapeXml(s.title) + "</a></li>\n";
  out += "</ol></nav>\n";
  for (const auto& s : doc.sections) {
    out += "<section id=\"" + escapeXml(s.id) + "\">\n<h2>" + escapeXml(s.title) + "</h2>\n";
    for (const auto& b : s.blocks) {
      switch (b.kind) {
        case ReportBlock::Kind::Paragraph: out += "<p>" + escapeXml(b.text) + "</p>\n"; break;
        case ReportBlock::Kind::Subheading: out += "<h3>" + escapeXml(b.text) + "</h3>\n"; break;
        case ReportBlock::Kind::Table: appendTable(out, b.table); break;
        case ReportBlock::Kind::Figure:
          out += "<figure id=\"" + escapeXml(b.figure.id) + "\">\n" + inlineSvg(b.figure.svg) + "<figcaption>" +
                 escapeXml(b.figure.caption) + "</figcaption>\n</figure>\n";
          break;
      }
    }
    out += "</section>\n";
  }
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace tmsarch
