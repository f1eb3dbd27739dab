#include <gtest/gtest.h>

#include "model/ProjectFile.h"

namespace tmsarch {
namespace {

TEST(ProjectFile, DefaultProjectRoundTripIsByteIdentical) {
  const std::string text(defaultProjectText());
  EXPECT_EQ(serializeProject(parseProject(text, "default")), text);
}

}  // namespace
}  // namespace tmsarch
