#include <gtest/gtest.h>

#include "model/ModeAnalysis.h"
#include "model/ProjectFile.h"

namespace tmsarch {
namespace {

TEST(ModeAnalysis, Placeholder) {
  EXPECT_EQ(defaultProject().modes.size(), 13u);
}

}  // namespace
}  // namespace tmsarch
