#include <gtest/gtest.h>

#include <graphviz/cgraph.h>

#include <cmath>
#include <regex>
#include <set>
#include <thread>

#include "../valves/HandArchitectures.h"
#include "model/ArchitectureFile.h"
#include "plant/ArchitectureDot.h"
#include "plant/ArchitectureGraphml.h"
#include "plant/ArchitectureLayout.h"
#include "plant/GraphvizLock.h"

namespace tmsarch {
namespace {

// Tags open and close in order, ignoring <?...?>, <!...> and self-closing tags.
bool tagsBalance(const std::string& xml) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!' || tag.back() == '/') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return false;
      stack.pop_back();
    } else {
      stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
    }
  }
  return stack.empty();
}

TEST(ArchitectureDot, ParsesBackWithEveryNodeAndLine) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const std::string dot = architectureToDot(p, a);
  std::lock_guard<std::mutex> lock(graphvizMutex());
  Agraph_t* g = agmemread(dot.c_str());
  ASSERT_NE(g, nullptr) << dot;
  EXPECT_EQ(agnnodes(g), static_cast<int>(a.nodes.size()));
  EXPECT_EQ(agnedges(g), static_cast<int>(a.lines.size()));
  for (std::size_t n = 0; n < a.nodes.size(); ++n) {
    const std::string id = nodeId(p, a, static_cast<int>(n));
    EXPECT_NE(agnode(g, const_cast<char*>(id.c_str()), 0), nullptr) << id;
  }
  int valves = 0, pumped = 0;
  for (Agnode_t* n = agfstnode(g); n; n = agnxtnode(g, n)) {
    const char* peripheries = agget(n, const_cast<char*>("peripheries"));
    if (peripheries && std::string(peripheries) == "2") ++pumped;
    for (Agedge_t* e = agfstout(g, n); e; e = agnxtout(g, e)) {
      const char* label = agget(e, const_cast<char*>("label"));
      if (label && std::string(label).rfind("V", 0) == 0) ++valves;
    }
  }
  EXPECT_EQ(valves, 4);
  EXPECT_EQ(pumped, 4);  // LCC, CHL, DT, RAD2
  agclose(g);
}

TEST(ArchitectureDot, ModeViewGreysClosedValvesAndColoursEachGroup) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const std::string dot = architectureToDot(p, a, ArchitectureView{1});  // mode 3 closes lines 6, 7
  const std::regex closed(R"re(\[id="L(\d+)"[^\]]*style=dashed)re");
  std::set<int> dashed;
  for (auto it = std::sregex_iterator(dot.begin(), dot.end(), closed); it != std::sregex_iterator(); ++it)
    dashed.insert(std::stoi((*it)[1]));
  EXPECT_EQ(dashed, (std::set<int>{6, 7}));
  for (int g = 0; g < 3; ++g) EXPECT_NE(dot.find(groupColour(g)), std::string::npos) << g;
  EXPECT_NE(dot.find("label=\"mode 3\""), std::string::npos);
}

TEST(ArchitectureSvg, IsWellFormedAndNamesEveryNode) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const std::string svg = architectureToSvg(p, a, ArchitectureView{0});
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_TRUE(tagsBalance(svg));
  for (std::size_t n = 0; n < a.nodes.size(); ++n)
    EXPECT_NE(svg.find("<title>" + nodeId(p, a, static_cast<int>(n)) + "</title>"), std::string::npos) << n;
  for (std::size_t l = 0; l < a.lines.size(); ++l)
    EXPECT_NE(svg.find("id=\"L" + std::to_string(l) + "\""), std::string::npos) << l;
}

TEST(ArchitectureGraphml, IsWellFormedWithEveryNodeLineAndSchedule) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const std::string xml = architectureToGraphml(p, a);
  EXPECT_TRUE(tagsBalance(xml));
  for (std::size_t n = 0; n < a.nodes.size(); ++n)
    EXPECT_NE(xml.find("<node id=\"" + nodeId(p, a, static_cast<int>(n)) + "\">"), std::string::npos) << n;
  std::size_t edges = 0;
  for (std::size_t pos = 0; (pos = xml.find("<edge ", pos)) != std::string::npos; ++pos) ++edges;
  EXPECT_EQ(edges, a.lines.size());
  // Line 6 (JC - JB) carries a valve that mode 3 closes; line 8 one that mode 1 closes.
  EXPECT_NE(xml.find("<edge id=\"L6\" source=\"J3\" target=\"J2\"><data key=\"valve\">true</data>"
                     "<data key=\"length_m\">1</data><data key=\"closed_in\">3</data>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<edge id=\"L8\" source=\"J3\" target=\"J5\"><data key=\"valve\">true</data>"
                     "<data key=\"length_m\">1</data><data key=\"closed_in\">1</data>"),
            std::string::npos)
      << xml;
}

TEST(ArchitectureLayout, EveryNodeAndEdgeIsPlacedAndEdgesMeetTheirNodes) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  for (const char* engine : {"neato", "dot"}) {
    const ArchitectureLayout layout = layoutArchitecture(p, a, ArchitectureView{1}, engine);
    ASSERT_EQ(layout.nodes.size(), a.nodes.size());
    ASSERT_EQ(layout.edges.size(), a.lines.size());
    EXPECT_GT(layout.width, 0);
    EXPECT_GT(layout.height, 0);
    for (const NodeLayout& n : layout.nodes) {
      EXPECT_GE(n.centre.x, 0) << n.id;
      EXPECT_LE(n.centre.x, layout.width) << n.id;
      EXPECT_GE(n.centre.y, 0) << n.id;
      EXPECT_LE(n.centre.y, layout.height) << n.id;
      EXPECT_GT(n.width, 0) << n.id;
    }
    for (const EdgeLayout& e : layout.edges) {
      ASSERT_GE(e.spline.size(), 4u) << engine << " L" << e.archLine;
      EXPECT_EQ((e.spline.size() - 1) % 3, 0u);
      // The spline starts at one end node's boundary and stops at the other's.
      auto near = [&](const LayoutPoint& q, int node) {
        const NodeLayout& n = layout.nodes[node];
        return std::abs(q.x - n.centre.x) <= n.width / 2 + 2 && std::abs(q.y - n.centre.y) <= n.height / 2 + 2;
      };
      const LayoutPoint& s = e.spline.front();
      const LayoutPoint& t = e.spline.back();
      EXPECT_TRUE((near(s, e.tail) && near(t, e.head)) || (near(s, e.head) && near(t, e.tail)))
          << engine << " L" << e.archLine;
      EXPECT_EQ(e.hasLabel, e.valve);
    }
    EXPECT_TRUE(layout.edges[6].closed);
    EXPECT_FALSE(layout.edges[8].closed);
    EXPECT_EQ(layout.edges[8].group, 0);  // mode 3: BAT with DT and RAD2
    EXPECT_TRUE(layout.nodes[0].pumped);  // LCC
    EXPECT_EQ(layout.nodes[0].label, "LCC\npump");
    EXPECT_EQ(layout.nodes[2].label, "CAB");
    EXPECT_EQ(layout.nodes[0].group, 1);
  }
}

TEST(ArchitectureLayout, ConcurrentCallersGetIdenticalLayouts) {
  // Graphviz is not thread-safe; the global mutex must make parallel callers
  // (the UI and a running study) safe and deterministic.
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const ArchitectureLayout reference = layoutArchitecture(p, a);
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) {
        const ArchitectureLayout layout = layoutArchitecture(p, a);
        for (std::size_t n = 0; n < layout.nodes.size(); ++n)
          if (layout.nodes[n].centre.x != reference.nodes[n].centre.x ||
              layout.nodes[n].centre.y != reference.nodes[n].centre.y)
            ++mismatches[t];
        if (architectureToSvg(p, a).find("</svg>") == std::string::npos) ++mismatches[t];
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(mismatches, (std::vector<int>(4, 0)));
}

}  // namespace
}  // namespace tmsarch
