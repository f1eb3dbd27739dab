#include "core/report/ArchitectureDrawing.h"

#include <exception>

#include "core/plant/ArchitectureDot.h"

namespace tmsarch {

std::string reportArchitectureDrawing(const Project& project, const Architecture& arch) {
  try {
    return architectureToSvg(project, arch, {}, "neato");
  } catch (const std::exception&) {
    return {};  // the page then lists the lines instead
  }
}

}  // namespace tmsarch
