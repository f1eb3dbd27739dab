#pragma once

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/model/Diagnostic.h"
#include "core/model/ProjectFile.h"

namespace tmsarch::testing {

using ojson = nlohmann::ordered_json;

inline ojson defaultProjectDocument() {
  return ojson::parse(defaultProjectText());
}

// Every diagnostic that loading `text` produces (empty when it loads).
inline std::vector<Diagnostic> problemsOfText(const std::string& text, const std::string& file = "p.json") {
  try {
    parseProject(text, file);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

// The default project changed by `edit`, then loaded.
inline std::vector<Diagnostic> problemsAfter(const std::function<void(ojson&)>& edit) {
  ojson doc = defaultProjectDocument();
  edit(doc);
  return problemsOfText(doc.dump(2));
}

inline std::string describe(const std::vector<Diagnostic>& ds) {
  return ds.empty() ? std::string("(no problems)") : formatDiagnostics(ds);
}

// Succeeds when some diagnostic sits at `where` and its message contains
// `text`.
inline ::testing::AssertionResult hasProblem(const std::vector<Diagnostic>& ds, const std::string& where,
                                             const std::string& text) {
  for (const auto& d : ds)
    if (d.where == where && d.message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no problem at " << where << " containing \"" << text << "\" in:\n"
                                       << describe(ds);
}

}  // namespace tmsarch::testing
