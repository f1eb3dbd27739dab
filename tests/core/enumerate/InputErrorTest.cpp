#include <gtest/gtest.h>

#include "core/enumerate/Enumerator.h"
#include "core/model/Diagnostic.h"
#include "core/model/ProjectFile.h"
#include "tests/core/enumerate/EnumerateTestSupport.h"

namespace tmsarch {
namespace {

// A heat transfer from a component to itself admits no cycle through two
// distinct components: the mode cannot be enabled. (The project validator
// rejects such a file; a project built in memory reaches the enumerator.)
// Otherwise every mode can be enabled: the two ports of A and of B are
// always reserved for their group, so two new lines A.b-B and B-A.a close a
// cycle, and isolation is always reachable with valves because groups'
// cycles never share a junction.
TEST(InputErrors, SelfLoopNamesModeAndEdge) {
  Project p = test::withModes(defaultProject(), {5});
  p.modes[0].edges.push_back({p.componentIndex("DT"), p.componentIndex("DT")});
  EnumerationOptions o;
  o.projectFile = "pickup.json";
  try {
    enumerateArchitectures(p, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const auto& d = e.diagnostics()[0];
    EXPECT_EQ(d.file, "pickup.json");
    EXPECT_EQ(d.where, "/modes/0/edges/2");
    EXPECT_NE(d.message.find("mode 5"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("DT -> DT"), std::string::npos) << d.message;
    EXPECT_FALSE(d.fix.empty());
  }
}

TEST(InputErrors, GroupWithoutPumpIsReported) {
  Project p = test::withModes(defaultProject(), {5});
  p.modes[0].edges = {{p.componentIndex("CAB"), p.componentIndex("BAT")}};
  EXPECT_THROW(enumerateArchitectures(p, EnumerationOptions{}), InputError);
}

TEST(InputErrors, TooManyComponents) {
  Project p = test::fourComponentProject();
  while (p.components.size() < 33) {
    Component c = p.components[1];
    c.id = std::to_string(p.components.size());
    c.id.insert(c.id.begin(), 'X');
    p.components.push_back(c);
  }
  try {
    enumerateArchitectures(p, EnumerationOptions{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].where, "/components");
  }
}

}  // namespace
}  // namespace tmsarch
