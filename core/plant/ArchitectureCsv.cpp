#include "core/plant/ArchitectureCsv.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/model/ArchitectureFile.h"
#include "core/plant/GroupComponentSet.h"
#include "core/plant/NumberedLabel.h"

namespace tmsarch {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string architectureToCsv(const Project& project, const Architecture& arch,
                              const std::vector<ExportedMode>& modes) {
  for (const ExportedMode& m : modes)
    if (m.modeIndex < 0 || m.modeIndex >= static_cast<int>(arch.modes.size()))
      throw std::invalid_argument("mode index " + std::to_string(m.modeIndex) + " is not a mode of architecture " +
                                  arch.id);
  std::ostringstream csv;
  csv.precision(10);
  csv << "line,id,from,to,length_m,valve,valve_id,closed_in";
  for (const ExportedMode& m : modes) {
    const std::string n = std::to_string(arch.modes[m.modeIndex].mode);
    csv << ",mode_" << n << ",mode_" << n << "_group";
    if (!m.lineFlow_Lpm.empty()) csv << ",mode_" << n << "_flow_Lpm";
  }
  csv << "\n";
  int valveNumber = 0;
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= static_cast<int>(arch.nodes.size()) || line.b < 0 ||
        line.b >= static_cast<int>(arch.nodes.size()))
      throw std::invalid_argument("line " + std::to_string(l) + " joins a node that does not exist");
    const int lineIndex = static_cast<int>(l);
    std::string closedIn;
    for (const ModeRouting& m : arch.modes)
      if (std::find(m.closedValves.begin(), m.closedValves.end(), lineIndex) != m.closedValves.end()) {
        if (!closedIn.empty()) closedIn += ' ';
        closedIn += std::to_string(m.mode);
      }
    csv << l << "," << numberedLabel("L", lineIndex) << "," << field(nodeId(project, arch, line.a)) << ","
        << field(nodeId(project, arch, line.b)) << "," << line.length_m << "," << (line.valve ? 1 : 0) << ","
        << (line.valve ? numberedLabel("V", ++valveNumber) : std::string()) << "," << closedIn;
    for (const ExportedMode& m : modes) {
      const ModeRouting& routing = arch.modes[m.modeIndex];
      const bool closed =
          std::find(routing.closedValves.begin(), routing.closedValves.end(), lineIndex) != routing.closedValves.end();
      std::string group;
      for (const GroupRouting& g : routing.groups)
        if (group.empty() && std::find(g.lines.begin(), g.lines.end(), lineIndex) != g.lines.end())
          group = groupComponentSet(project, g);
      csv << "," << (line.valve ? (closed ? "closed" : "open") : "") << "," << field(group);
      if (!m.lineFlow_Lpm.empty()) csv << "," << (l < m.lineFlow_Lpm.size() ? m.lineFlow_Lpm[l] : 0.0);
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace tmsarch
