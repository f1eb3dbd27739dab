// The report's tuning section (docs/method.md#tuning): the table holds each
// tuned architecture's objectives, gain and fronts as the study has them.

#include <gtest/gtest.h>

#include "core/report/HtmlReport.h"
#include "core/report/StudyReport.h"
#include "core/report/TuningReport.h"
#include "tests/core/study/SyntheticStudy.h"

namespace tmsarch {
namespace {

TEST(TuningReport, TableShowsObjectivesGainAndBothFronts) {
  const Project& p = defaultProject();
  StudyResult study = testing::syntheticStudy(p);
  ASSERT_GE(study.architectures.size(), 2u);
  study.tuning.ran = true;
  study.tuning.settings = p.tuning;
  study.tuning.candidates = 2;
  study.tuning.simulations = 70;
  study.tuning.entered = {study.architectures[1].arch.id};
  ArchitectureTuning a;
  a.nominalObjective = 2.0;
  a.tunedObjective = 1.9;
  a.evaluations = 40;
  study.architectures[0].tuning = a;
  study.architectures[0].pareto = true;
  study.architectures[0].tunedPareto = true;
  ArchitectureTuning b = a;
  b.nominalObjective = 2.5;
  b.tunedObjective = 2.5;
  b.evaluations = 31;
  study.architectures[1].tuning = b;
  study.architectures[1].pareto = false;
  study.architectures[1].tunedPareto = true;

  const ReportTable t = tuningTable(study);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], study.architectures[0].arch.id);
  EXPECT_EQ(t.rows[0][2], "2.0000");
  EXPECT_EQ(t.rows[0][3], "1.9000");
  EXPECT_EQ(t.rows[0][4], "0.1000 (5.0 %)");
  EXPECT_EQ(t.rows[0][5], "40");
  EXPECT_EQ(t.rows[0][6], "yes");
  EXPECT_EQ(t.rows[1][4], "0.0000 (0.0 %)");
  EXPECT_EQ(t.rows[1][6], "no");
  EXPECT_EQ(t.rows[1][7], "yes");

  const std::string html = renderHtmlReport(buildStudyReport(p, study, {}));
  EXPECT_NE(html.find("Tuned control"), std::string::npos);
  EXPECT_NE(html.find("Entered the front by tuning: " + study.architectures[1].arch.id + "; left it: none."),
            std::string::npos);
  EXPECT_NE(html.find("(70 simulations in all)"), std::string::npos);
}

TEST(TuningReport, AStudyWithoutTuningHasNoSection) {
  const Project& p = defaultProject();
  const std::string html = renderHtmlReport(buildStudyReport(p, testing::syntheticStudy(p), {}));
  EXPECT_EQ(html.find("Tuned control"), std::string::npos);
}

}  // namespace
}  // namespace tmsarch
