#include "core/plant/SvgValveSymbols.h"

#include <sstream>

namespace tmsarch {

std::string addValveSymbols(const std::string& svg, const std::vector<ValveMark>& marks) {
  std::string out = svg;
  for (const ValveMark& m : marks) {
    const std::string open = "<g id=\"L" + std::to_string(m.line) + "\" class=";
    const std::size_t group = out.find(open);
    if (group == std::string::npos) continue;
    const std::size_t end = out.find("</g>", group);
    if (end == std::string::npos) continue;
    std::ostringstream path;
    path << "<path class=\"valve-symbol " << (m.closed ? "closed" : "open") << "\" fill=\""
         << (m.closed ? "#bdbdbd" : "white") << "\" stroke=\"" << (m.closed ? "#757575" : m.colour)
         << "\" stroke-width=\"1.6\" transform=\"translate(" << m.at.x << "," << -m.at.y << ") rotate("
         << (-m.angleDeg + 90) << ")\" d=\"M-7,-7 L7,7 L7,-7 L-7,7 Z\"/>\n";
    out.insert(end, path.str());
  }
  return out;
}

}  // namespace tmsarch
