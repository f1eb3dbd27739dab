#include "core/enumerate/CanonicalForm.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

// nauty's Debian build declares its work arrays C11 thread-local, which C++
// spells thread_local; this is also what makes densenauty safe to call from
// the sampling threads. nauty must stay out of every other translation unit
// (its `boolean` clashes with Graphviz's).
#define _Thread_local thread_local
#include <nauty/nauty.h>
#undef _Thread_local

namespace tmsarch {
namespace {

std::uint64_t mixHash(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  h ^= h >> 31;
  h *= 0x9e3779b97f4a7c15ull;
  h ^= h >> 29;
  return h;
}

}  // namespace

CanonicalForm canonicalForm(const Architecture& arch) {
  const int nodes = static_cast<int>(arch.nodes.size());
  const int lines = static_cast<int>(arch.lines.size());
  const int n = nodes + lines;
  CanonicalForm out;
  if (n == 0) {
    out.encoding = "empty";
    out.digest = std::string(32, '0');
    return out;
  }
  const int m = SETWORDSNEEDED(n);
  std::vector<graph> g(static_cast<std::size_t>(m) * n, 0), canon(static_cast<std::size_t>(m) * n, 0);
  for (int l = 0; l < lines; ++l) {
    const int v = nodes + l;
    for (int end : {arch.lines[l].a, arch.lines[l].b}) {
      ADDONEEDGE(g.data(), v, end, m);
    }
  }

  // Cells: each component alone, in component order; then junctions; then lines.
  std::vector<int> components, junctions;
  for (int x = 0; x < nodes; ++x)
    (arch.nodes[x].kind == ArchNode::Kind::Component ? components : junctions).push_back(x);
  std::vector<std::pair<int, int>> byComponent;
  for (int x : components) byComponent.push_back({arch.nodes[x].component, x});
  std::sort(byComponent.begin(), byComponent.end());
  std::vector<int> lab, ptn;
  for (auto [c, x] : byComponent) {
    lab.push_back(x);
    ptn.push_back(0);
  }
  for (std::size_t i = 0; i < junctions.size(); ++i) {
    lab.push_back(junctions[i]);
    ptn.push_back(i + 1 < junctions.size() ? 1 : 0);
  }
  for (int l = 0; l < lines; ++l) {
    lab.push_back(nodes + l);
    ptn.push_back(l + 1 < lines ? 1 : 0);
  }
  std::vector<int> orbits(n);

  DEFAULTOPTIONS_GRAPH(options);
  options.getcanon = TRUE;
  options.defaultptn = FALSE;
  statsblk stats;
  densenauty(g.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n, canon.data());

  // The component identities of the cells are part of the form.
  std::string enc;
  auto put = [&](std::uint64_t x) { enc.append(reinterpret_cast<const char*>(&x), sizeof x); };
  put(static_cast<std::uint64_t>(n));
  put(static_cast<std::uint64_t>(lines));
  put(static_cast<std::uint64_t>(junctions.size()));
  for (auto [c, x] : byComponent) put(static_cast<std::uint64_t>(c));
  for (graph word : canon) put(static_cast<std::uint64_t>(word));
  out.encoding = std::move(enc);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(mixHash(out.encoding, 0)),
                static_cast<unsigned long long>(mixHash(out.encoding, 0x5bd1e995u)));
  out.digest = hex;
  return out;
}

void releaseCanonicalFormBuffers() {
  nauty_freedyn();
  nautil_freedyn();
  naugraph_freedyn();
}

}  // namespace tmsarch
