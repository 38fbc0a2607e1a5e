#include "ui/html_report.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/ui/report_fixtures.h"

namespace rgbd::ui {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(HtmlReportTest, OnePageWithTheTablesAndEveryPlotInline) {
  test::TempDir dir;
  const tracking::EvalReport report = test::MakeSmallReport(dir.path());
  const auto out = dir / "report";
  WriteHtmlReport(report, out);
  const std::string html = test::ReadFile(out / "index.html");
  ASSERT_FALSE(html.empty());
  // 3 success plots, 3 error-type charts, a centre-error plot per sequence.
  EXPECT_EQ(Count(html, "<svg"), 3 + 3 + 2);
  EXPECT_EQ(Count(html, "<?xml"), 0);
  EXPECT_GE(Count(html, ">exact<"), 3);
  EXPECT_GE(Count(html, ">late<"), 3);
  // "exact" is first in every column of the category table.
  EXPECT_NE(html.find("100.0 (1)"), std::string::npos);
  for (const char* plot : {"success_all", "success_occlusion", "success_no_occlusion",
                           "type_errors_all", "center_error_occ", "center_error_free"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / (std::string(plot) + ".png"))) << plot;
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / (std::string(plot) + ".svg"))) << plot;
  }
}

TEST(HtmlReportTest, EveryTrackerHasASectionWithAStableAnchor) {
  EXPECT_EQ(TrackerAnchor("kcf"), "tracker-kcf");
  EXPECT_EQ(TrackerAnchor("RGBD-Occ.2"), "tracker-RGBD-Occ.2");
  EXPECT_EQ(TrackerAnchor("my tracker"), "tracker-my_20tracker");
  EXPECT_EQ(TrackerAnchor("a_b"), "tracker-a_5fb");  // never the same as "a b" or "a/b"
  EXPECT_NE(TrackerAnchor("a b"), TrackerAnchor("a_b"));
  test::TempDir dir;
  const tracking::EvalReport report = test::MakeSmallReport(dir.path());
  const auto out = dir / "report";
  WriteHtmlReport(report, out);
  const std::string html = test::ReadFile(out / "index.html");
  ASSERT_FALSE(report.trackers.empty());
  for (const tracking::TrackerEvaluation& tracker : report.trackers) {
    const std::string id = "<section id=\"" + TrackerAnchor(tracker.name) + "\">";
    EXPECT_EQ(Count(html, id), 1) << id;
  }
}

TEST(HtmlReportTest, TheWriterInStepsWritesTheSamePageAtItsLastStep) {
  test::TempDir dir;
  const tracking::EvalReport report = test::MakeSmallReport(dir.path());
  WriteHtmlReport(report, dir / "whole");
  HtmlReportWriter writer(report, dir / "steps");
  // 3 success plots, 3 error-type charts, the tables, a centre-error plot
  // per sequence, the page.
  EXPECT_EQ(writer.steps(), 3 + 3 + 1 + static_cast<int>(report.sequences.size()) + 1);
  int steps = 0;
  while (writer.Step()) {
    ++steps;
    EXPECT_FALSE(std::filesystem::exists(dir / "steps" / "index.html")) << steps;
  }
  EXPECT_EQ(steps + 1, writer.steps());
  EXPECT_EQ(writer.done(), writer.steps());
  EXPECT_FALSE(writer.Step());  // nothing more
  EXPECT_EQ(test::ReadFile(dir / "steps" / "index.html"),
            test::ReadFile(dir / "whole" / "index.html"));
}

TEST(HtmlReportTest, AnUnwritableFolderIsAnErrorNamingIt) {
  test::TempDir dir;
  const tracking::EvalReport report = test::MakeSmallReport(dir.path());
  const auto blocker = dir / "file";
  test::WriteFile(blocker, "not a folder");
  try {
    WriteHtmlReport(report, blocker / "report");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rgbd::ui
