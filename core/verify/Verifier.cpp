#include "core/verify/Verifier.h"

#include "core/model/Diagnostic.h"
#include "core/model/ModeAnalysis.h"
#include "core/plant/PlantBuilder.h"
#include "core/verify/HydraulicCheck.h"
#include "core/verify/PlantModeCheck.h"
#include "core/verify/StructureCheck.h"

namespace tmsarch {

VerificationReport verifyArchitecture(const Project& project, const Architecture& arch) {
  return verifyArchitectureWith(project, arch, VerificationOptions{});
}

VerificationReport verifyArchitectureWith(const Project& project, const Architecture& arch,
                                          const VerificationOptions& options) {
  VerificationReport report;
  std::vector<ModeAnalysis> analyses;
  try {
    analyses = analyzeModes(project);
  } catch (const InputError& e) {
    report.issues.push_back({0, std::string("the project's modes cannot be analysed: ") + e.what()});
    return report;
  }
  if (!checkStructure(project, arch, analyses, report.issues)) return report;
  PlantNetwork plant;
  try {
    plant = buildPlant(project, arch);
  } catch (const InputError& e) {
    report.issues.push_back({0, std::string("no plant can be built: ") + e.what()});
    return report;
  }
  for (std::size_t m = 0; m < project.modes.size(); ++m) {
    const std::size_t before = report.issues.size();
    checkPlantMode(project, plant, static_cast<int>(m), analyses[m], report.issues);
    // A topologically broken mode gives meaningless flows; report the cause only.
    if (options.hydraulics && report.issues.size() == before)
      checkHydraulics(project, plant, static_cast<int>(m), analyses[m], options, report.issues);
  }
  return report;
}

}  // namespace tmsarch
