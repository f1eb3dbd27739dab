#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// The architecture export (docs/method.md#files), format "tmsarch-architecture/1": the
// reduced graph, per-mode groups with their preserved lines and closed
// valves, and the complexity. Node ids are component ids for components and
// "J<n>" (n = 1, 2, ... in node order) for junctions; line ids are the
// indices into Architecture::lines.
//
// Loading checks structure only (references resolve, types are right); the
// meaning (degrees, valves, isolation) is the verifier's business, so a
// hand-broken file still loads and is then rejected with a reason.
// Largest architecture a file may hold (docs/method.md#faults). Enumerated
// architectures have a few dozen of each; the verifier and the plant builder
// are checked to stay fast up to these sizes (tests/faults).
constexpr std::size_t kMaxArchitectureNodes = 5000;
constexpr std::size_t kMaxArchitectureLines = 10000;
// An enumerated architecture file is a few kilobytes; one at the caps above
// is about 1.5 MB. Larger files are refused before they are parsed.
constexpr std::size_t kMaxArchitectureFileBytes = 4u << 20;

nlohmann::json architectureToJson(const Project& project, const Architecture& arch);
std::string serializeArchitecture(const Project& project, const Architecture& arch);
Architecture architectureFromJson(const Project& project, const nlohmann::json& json, const std::string& file);
Architecture parseArchitecture(const Project& project, std::string_view text, const std::string& file);
Architecture loadArchitecture(const Project& project, const std::string& path);
// Atomic: write a temporary file beside `path`, then rename it over.
void saveArchitecture(const Project& project, const Architecture& arch, const std::string& path);

// "LCC" or "J3".
std::string nodeId(const Project& project, const Architecture& arch, int node);

}  // namespace tmsarch
