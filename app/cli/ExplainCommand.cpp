#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"
#include "core/report/FrontExplanationReport.h"
#include "core/study/FrontExplanation.h"
#include "core/study/StudyDirectoryReader.h"

namespace tmsarch::cli {

namespace {

std::vector<std::string> splitIds(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream in(text);
  std::string id;
  while (std::getline(in, id, ','))
    if (!id.empty()) ids.push_back(id);
  return ids;
}

void printTable(const ReportTable& t, std::ostream& out) {
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "  |  " : "  ") << row[c];
    out << "\n";
  }
}

}  // namespace

int explainCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("explain", "DIR [--set IDS] [--folds K] [--seed S] [--depth D] [--json FILE]",
                 "Explains the Pareto front of a finished study directory (docs/method.md#explaining-the-front): "
                 "structural features of every verified architecture, a shallow decision tree that separates the "
                 "front (or the architectures given with --set) from the others, its accuracy on architectures held "
                 "out by k-fold cross-validation, and the features ranked by permutation importance. Prints the "
                 "summary, the rules and the ranking. Exit 0, or 2 on bad input.");
  cl.positionals("DIR", "a study directory written by tmsarch-cli study");
  cl.option("--set", "IDS", "comma-separated architecture ids to explain instead of the Pareto front");
  cl.option("--folds", "K", "cross-validation folds (default 5; capped by the smaller class)");
  cl.option("--seed", "S", "seed of the folds and the permutations (default 1)");
  cl.option("--depth", "D", "largest depth of the tree (default 2)");
  cl.option("--json", "FILE", "also write the features, the tree and the ranking as JSON (tmsarch-features/1)");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() != 1) {
    err << "tmsarch-cli explain: give one study directory (the --out DIR of tmsarch-cli study)\n";
    return kExitBadInput;
  }
  ExplainOptions options;
  if (cl.has("--folds")) {
    auto k = cl.integer("--folds", 2, 1000, err);
    if (!k) return kExitBadInput;
    options.folds = static_cast<int>(*k);
  }
  if (cl.has("--seed")) {
    auto s = cl.integer("--seed", 0, std::numeric_limits<long long>::max(), err);
    if (!s) return kExitBadInput;
    options.seed = static_cast<std::uint64_t>(*s);
  }
  if (cl.has("--depth")) {
    auto d = cl.integer("--depth", 1, 6, err);
    if (!d) return kExitBadInput;
    options.tree.maxDepth = static_cast<int>(*d);
  }
  const std::vector<std::string> set = cl.has("--set") ? splitIds(*cl.value("--set")) : std::vector<std::string>{};
  if (cl.has("--set") && set.empty()) {
    err << "tmsarch-cli explain: --set names no architecture (give ids such as arch-001,arch-007)\n";
    return kExitBadInput;
  }
  FrontExplanation e;
  try {
    StudyDirectoryOptions read;
    read.timeSeries = false;  // the features need the metrics only
    const LoadedStudy loaded = readStudyDirectory(cl.positional()[0], read);
    e = explainFront(loaded.project, loaded.study, options, set);
    if (auto json = cl.value("--json")) writeFileAtomically(*json, frontExplanationToJson(e).dump(2) + "\n");
  } catch (const InputError& ex) {
    printDiagnostics(ex, err);
    return kExitBadInput;
  }
  out << shareSentence(e) << "\n";
  if (const std::string common = commonSentence(e); !common.empty()) out << "\n" << common << "\n";
  if (!e.rules.empty()) {
    out << "\nrules of the tree for the " << e.setName << " set (" << e.setName << " | others):\n";
    printTable(setRulesTable(e), out);
  }
  if (!e.ranking.empty()) {
    out << "\nfeatures ranked (feature | best single test | its balanced accuracy | permutation importance):\n";
    ReportTable t = featureRankingTable(e, 10);
    for (auto& row : t.rows) row.erase(row.begin());
    printTable(t, out);
  }
  return kExitOk;
}

}  // namespace tmsarch::cli
