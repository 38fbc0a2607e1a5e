// The evaluation job on the real PTB ground truths (bear_front: 281 frames,
// 46 without a box; new_ex_occ4: 51 frames, 3 without a box) against results
// derived from them with known answers; threads, shards, merge and reports.
#include "tests/warning_capture.h"
#include "tracking/eval/eval_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {
namespace {

namespace fs = std::filesystem;

// Frame counts of the fixtures, by hand from the files.
constexpr int kBearFrames = 281;
constexpr int kBearAbsent = 46;
constexpr int kOccFrames = 51;
constexpr int kOccAbsent = 3;
constexpr int kFrames = kBearFrames + kOccFrames;  // 332
constexpr int kAbsent = kBearAbsent + kOccAbsent;  // 49

using test::WarningCapture;

std::vector<TrackResult> Shifted(const std::vector<MaybeBox>& truth,
                                 double fraction_of_width) {
  std::vector<TrackResult> out;
  for (const MaybeBox& box : truth) {
    TrackResult r;
    if (box) r.box = Box{box->x + fraction_of_width * box->w, box->y, box->w, box->h};
    out.push_back(r);
  }
  return out;
}

// The dataset DIR/{bear_front,new_ex_occ4} with a manifest, and results for
//   perfect: the ground truth written by hand as x1,y1,x2,y2 (NaN rows kept);
//   third:   every box shifted right by w/2: IoU (w/2)/(3w/2) = 1/3 exactly;
//   half:    shifted by w/3: IoU (2/3)/(4/3) = 0.5 up to rounding;
//   none:    NaN rows only;
//   mixed:   perfect on bear_front, NaN rows on new_ex_occ4.
class EvalJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto shared = test::SharedDataDir();
    if (!shared) GTEST_SKIP() << "../shared/data is not present";
    dataset_ = dir_ / "dataset";
    results_ = dir_ / "results";
    for (const std::string name : {"bear_front", "new_ex_occ4"}) {
      fs::create_directories(dataset_ / name);
      fs::copy_file(*shared / "ptb" / name / (name + ".txt"),
                    dataset_ / name / (name + ".txt"));
      truth_.push_back(ReadPtbGroundTruth(dataset_ / name / (name + ".txt")));
    }
    test::WriteFile(dataset_ / "manifest.json", R"({"sequences": [
        {"name": "bear_front", "categories": ["animal", "large", "fast", "occlusion", "active"]},
        {"name": "new_ex_occ4", "categories": ["human", "small", "fast", "occlusion", "passive"]}
      ]})");
    ASSERT_EQ(static_cast<int>(truth_[0].size()), kBearFrames);
    ASSERT_EQ(static_cast<int>(truth_[1].size()), kOccFrames);
    const std::vector<std::string> names = {"bear_front", "new_ex_occ4"};
    for (const char* tracker : {"third", "half", "none"})
      fs::create_directories(results_ / tracker);
    for (int s = 0; s < 2; ++s) {
      std::string text;
      for (const MaybeBox& box : truth_[s]) {
        if (!box) {
          text += "NaN,NaN,NaN,NaN\n";
          continue;
        }
        std::ostringstream line;
        line << box->x << "," << box->y << "," << box->x + box->w << ","
             << box->y + box->h;
        text += line.str() + "\n";
      }
      Write("perfect", names[s], text);
      WritePtbResults(File("third", names[s]), Shifted(truth_[s], 0.5), false);
      WritePtbResults(File("half", names[s]), Shifted(truth_[s], 1.0 / 3.0), false);
      WritePtbResults(
          File("none", names[s]), std::vector<TrackResult>(truth_[s].size()), false);
      Write("mixed", names[s], s == 0 ? text : test::ReadFile(File("none", names[s])));
    }
  }

  fs::path File(const std::string& tracker, const std::string& sequence) const {
    return results_ / tracker / (sequence + ".txt");
  }
  void Write(const std::string& tracker,
             const std::string& sequence,
             const std::string& text) {
    fs::create_directories(results_ / tracker);
    test::WriteFile(File(tracker, sequence), text);
  }

  EvalJobOptions Options(std::vector<std::string> trackers) const {
    EvalJobOptions options;
    options.dataset_dir = dataset_;
    options.results_dir = results_;
    options.trackers = std::move(trackers);
    options.num_threads = 2;
    return options;
  }

  EvalReport Run(const EvalJobOptions& options) const {
    std::optional<EvalReport> report = EvalJob(options).Run();
    EXPECT_TRUE(report.has_value());
    return report ? *report : EvalReport();
  }

  test::TempDir dir_;
  fs::path dataset_;
  fs::path results_;
  std::vector<std::vector<MaybeBox>> truth_;
};

TEST_F(EvalJobTest, GroundTruthAgainstItselfIsPerfect) {
  const EvalReport report = Run(Options({"perfect"}));
  ASSERT_EQ(report.sequences.size(), 2u);
  EXPECT_EQ(report.sequences[0].name, "bear_front");
  EXPECT_EQ(report.sequences[1].index, 1);
  const TrackerEvaluation& perfect = report.trackers.at(0);
  EXPECT_EQ(perfect.all.frames, kFrames);
  EXPECT_EQ(perfect.all.Success(), 1.0);
  EXPECT_EQ(perfect.all.Auc(), 1.0);
  EXPECT_EQ(perfect.all.SuccessCurve(), std::vector<double>(101, 1.0));
  EXPECT_EQ(perfect.all.type1 + perfect.all.type2 + perfect.all.type3, 0);
  EXPECT_EQ(perfect.mean_center_error, 0.0);
  EXPECT_EQ(perfect.sequences[0].frames.Size(), kBearFrames);
  EXPECT_EQ(perfect.sequences[1].counts.frames, kOccFrames);
  // Every prediction has IoU 1: precision = recall = F = 1.
  EXPECT_EQ(perfect.long_term.f_score, 1.0);
  EXPECT_EQ(perfect.long_term.recall, 1.0);
}

TEST_F(EvalJobTest, ShiftByHalfAWidthGivesATerceOfOverlap) {
  const EvalReport report = Run(Options({"third", "none"}));
  const TrackerEvaluation& third = report.trackers[0];
  // Visible frames: IoU 1/3 passes r_t = 0 .. 0.33; absent frames (r = 1) pass
  // every threshold.
  for (const SequenceEvaluation& s : third.sequences) {
    for (int i = 0; i < s.frames.Size(); ++i) {
      EXPECT_EQ(s.frames.overlaps[i],
                s.frames.cases[i] == FrameCase::kBoth ? 1.0 / 3.0 : 1.0);
    }
  }
  const std::vector<double> curve = third.all.SuccessCurve();
  EXPECT_EQ(curve[33], 1.0);
  EXPECT_DOUBLE_EQ(curve[34], static_cast<double>(kAbsent) / kFrames);
  // AUC = (34 + 67 x 49/332) / 101.
  EXPECT_DOUBLE_EQ(third.all.Auc(),
                   (34.0 * kFrames + 67.0 * kAbsent) / (101.0 * kFrames));
  EXPECT_DOUBLE_EQ(third.all.Success(), static_cast<double>(kAbsent) / kFrames);
  EXPECT_DOUBLE_EQ(third.all.Errors().type1,
                   static_cast<double>(kFrames - kAbsent) / kFrames);
  EXPECT_EQ(third.all.type2 + third.all.type3, 0);
  // Per sequence: bear_front alone.
  EXPECT_DOUBLE_EQ(third.sequences[0].counts.Success(),
                   static_cast<double>(kBearAbsent) / kBearFrames);
  // Centre error w/2 on every visible frame.
  const SequenceEvaluation& bear = third.sequences[0];
  EXPECT_EQ(bear.frames.center_errors[0], 0.5 * truth_[0][0]->w);
  // Precision = recall = 1/3 in both sequences.
  EXPECT_DOUBLE_EQ(third.long_term.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(third.long_term.f_score, 1.0 / 3.0);

  // No box at all: only the absent frames succeed, at every threshold; the
  // visible ones are Type III.
  const TrackerEvaluation& none = report.trackers[1];
  EXPECT_DOUBLE_EQ(none.all.Auc(), static_cast<double>(kAbsent) / kFrames);
  EXPECT_DOUBLE_EQ(none.all.Errors().type3,
                   static_cast<double>(kFrames - kAbsent) / kFrames);
  EXPECT_TRUE(std::isnan(none.mean_center_error));
  EXPECT_TRUE(std::isnan(none.long_term.f_score));
}

TEST_F(EvalJobTest, ShiftByAThirdOfTheWidthGivesHalfOverlap) {
  EvalJobOptions options = Options({"half"});
  options.evaluation.threshold = 0.49;
  const EvalReport below = Run(options);
  for (const SequenceEvaluation& s : below.trackers[0].sequences) {
    for (int i = 0; i < s.frames.Size(); ++i) {
      if (s.frames.cases[i] == FrameCase::kBoth) {
        EXPECT_NEAR(s.frames.overlaps[i], 0.5, 1e-12);
      }
    }
  }
  EXPECT_EQ(below.trackers[0].all.Success(), 1.0);
  options.evaluation.threshold = 0.51;
  EXPECT_DOUBLE_EQ(Run(options).trackers[0].all.Success(),
                   static_cast<double>(kAbsent) / kFrames);
}

TEST_F(EvalJobTest, CategoryTablePoolsFramesAndRanksWithTies) {
  const EvalReport report = Run(Options({"perfect", "third", "none", "mixed"}));
  const CategoryTable& table = report.table;
  const auto column = [&](const std::string& c) {
    return std::find(table.categories.begin(), table.categories.end(), c) -
           table.categories.begin();
  };
  // mixed pools 281 perfect frames and 3 absent ones of new_ex_occ4's 51.
  EXPECT_DOUBLE_EQ(table.success[3][column("occlusion")],
                   (kBearFrames + kOccAbsent) / 332.0);
  EXPECT_DOUBLE_EQ(table.success[3][column("human")],
                   static_cast<double>(kOccAbsent) / kOccFrames);
  EXPECT_EQ(table.success[3][column("animal")], 1.0);
  // animal (bear_front): perfect and mixed tie first, third and none tie third.
  EXPECT_EQ(table.ranks[0][column("animal")], 1);
  EXPECT_EQ(table.ranks[3][column("animal")], 1);
  EXPECT_EQ(table.ranks[1][column("animal")], 3);
  EXPECT_EQ(table.ranks[2][column("animal")], 3);
  // human (new_ex_occ4): three-way tie for second.
  EXPECT_EQ(table.ranks[3][column("human")], 2);
  EXPECT_EQ(table.ranks[1][column("human")], 2);
  // Columns without sequences are neither rated nor ranked.
  EXPECT_EQ(table.sequences[column("rigid")], 0);
  EXPECT_TRUE(std::isnan(table.success[0][column("rigid")]));
  EXPECT_EQ(table.ranks[0][column("no_occlusion")], 0);
  EXPECT_EQ(table.sequences[column("fast")], 2);
  // 8 ranked columns: third: animal large active fast occlusion 3, human
  // small passive 2 -> 21/8; mixed: 1,1,1 + 2 x 5 -> 13/8.
  EXPECT_EQ(table.avg_ranks,
            (std::vector<double>{1.0, 21.0 / 8.0, 21.0 / 8.0, 13.0 / 8.0}));
  // The report writer's subsets: occlusion pools both sequences.
  EXPECT_EQ(report.trackers[3].Category("occlusion").frames, kFrames);
  EXPECT_EQ(report.trackers[3].Category("no_occlusion").frames, 0);
  EXPECT_THROW(report.trackers[3].Category("fuzzy"), std::invalid_argument);

  // The terminal table: Table 1 layout, rows by average rank.
  const std::string text = FormatCategoryTable(report);
  EXPECT_NE(text.find("100.0(1)"), std::string::npos) << text;
  EXPECT_LT(text.find("perfect"), text.find("mixed"));
  EXPECT_LT(text.find("mixed"), text.find("third"));
  EXPECT_NE(text.find("mixed            1.62"), std::string::npos) << text;  // 13/8
  EXPECT_NE(text.find("5.9(2)"), std::string::npos) << text;  // human: 3/51 = 5.88 %
}

TEST_F(EvalJobTest, ThreadsDoNotChangeTheReport) {
  EvalJobOptions options = Options({});  // every tracker folder
  options.num_threads = 1;
  const std::string one = ReportToJson(Run(options), true);
  options.num_threads = 3;
  EXPECT_EQ(ReportToJson(Run(options), true), one);
  EXPECT_EQ(Run(options).trackers.size(), 5u);
}

TEST_F(EvalJobTest, ShardsMergeIntoTheWholeReport) {
  const EvalJobOptions whole = Options({"perfect", "third", "mixed"});
  const std::string expected = ReportToJson(Run(whole), true);
  std::vector<fs::path> files;
  for (int i = 0; i < 2; ++i) {
    EvalJobOptions options = whole;
    options.shard = {i, 2};
    const EvalReport shard = Run(options);
    ASSERT_EQ(shard.sequences.size(), 1u);
    EXPECT_EQ(shard.sequences[0].index, i);
    files.push_back(dir_ / ("shard" + std::to_string(i) + ".json"));
    WriteReportJson(files.back(), shard, true);
  }
  // Any order.
  EXPECT_EQ(ReportToJson(MergeShardFiles({files[1], files[0]}), true), expected);
  // A report round-trips through its JSON.
  WriteReportJson(dir_ / "whole.json", Run(whole), true);
  EXPECT_EQ(ReportToJson(ReadReportJson(dir_ / "whole.json"), true), expected);

  // A missing shard, a shard given twice, other options: refused.
  EXPECT_THROW(MergeShardFiles({files[0]}), DataError);
  EXPECT_THROW(MergeShardFiles({files[0], files[0]}), DataError);
  EvalJobOptions other = whole;
  other.shard = {1, 2};
  other.evaluation.threshold = 0.6;
  WriteReportJson(dir_ / "other.json", Run(other), true);
  try {
    MergeShardFiles({files[0], dir_ / "other.json"});
    ADD_FAILURE() << "merged shards with different thresholds";
  } catch (const DataError& e) {
    EXPECT_NE(e.file().find("other.json"), std::string::npos) << e.what();
  }
  // A report without per-frame data cannot be merged.
  WriteReportJson(dir_ / "slim.json", Run(whole), false);
  EXPECT_THROW(ReadReportJson(dir_ / "slim.json"), DataError);
  test::WriteFile(dir_ / "other_format.json", R"({"trackers": {}})");
  EXPECT_THROW(ReadReportJson(dir_ / "other_format.json"), DataError);
}

// Once nlohmann's raw type_error.302 (through doc.value()), then a dump() of
// whatever the value was.
TEST_F(EvalJobTest, AReportWithAVersionOfAnotherTypeIsRefusedByName) {
  test::WriteFile(dir_ / "v.json",
                  R"({"format": "rgbdtrack-eval", "version": "one"})");
  try {
    ReadReportJson(dir_ / "v.json");
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("v.json: report version \"one\" is not supported"),
              std::string::npos)
        << e.what();
  }
  test::WriteFile(dir_ / "f.json", R"({"format": 3, "version": 1})");
  EXPECT_THROW(ReadReportJson(dir_ / "f.json"), DataError);
  test::WriteFile(dir_ / "deep.json",
                  R"({"format": "rgbdtrack-eval", "version": )" +
                      std::string(100000, '[') + std::string(100000, ']') + "}");
  EXPECT_THROW(ReadReportJson(dir_ / "deep.json"), DataError);
}

TEST_F(EvalJobTest, ParsesShardsOneBased) {
  EXPECT_EQ(ParseShard("2/4")->index, 1);
  EXPECT_EQ(ParseShard("2/4")->count, 4);
  EXPECT_EQ(ToString(*ParseShard("4/4")), "4/4");
  for (const char* bad : {"0/4", "5/4", "1/0", "a/b", "3", "", "-1/2", "1/2/3"}) {
    EXPECT_FALSE(ParseShard(bad).has_value()) << bad;
  }
  // Sequence i goes to shard i % N.
  EXPECT_TRUE((Shard{1, 3}.Contains(4)));
  EXPECT_FALSE((Shard{1, 3}.Contains(5)));
}

TEST_F(EvalJobTest, MissingResultsAreAnErrorUnlessAllowed) {
  fs::remove(File("mixed", "new_ex_occ4"));
  fs::remove(File("third", "bear_front"));
  try {
    EvalJob(Options({"mixed", "third"})).Run();
    ADD_FAILURE() << "no error for missing results";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 results files not found"), std::string::npos) << what;
    EXPECT_NE(what.find(File("mixed", "new_ex_occ4").string()), std::string::npos)
        << what;
    EXPECT_NE(what.find(File("third", "bear_front").string()), std::string::npos) << what;
  }
  EvalJobOptions options = Options({"mixed"});
  options.allow_missing = true;
  WarningCapture capture;
  const EvalReport report = Run(options);
  const SequenceEvaluation& missing = report.trackers[0].sequences[1];
  EXPECT_TRUE(missing.missing_results);
  // Scored as "no box" on the 51 frames: the same as mixed's NaN rows.
  EXPECT_EQ(missing.counts.frames, kOccFrames);
  EXPECT_EQ(missing.counts.type3, kOccFrames - kOccAbsent);
  ASSERT_EQ(capture.Warnings().size(), 1u);
  EXPECT_NE(capture.Warnings()[0].find("new_ex_occ4.txt"), std::string::npos);
  // An unknown tracker folder is an error even then.
  options.trackers = {"mixed", "nosuch"};
  EXPECT_THROW(EvalJob(options).Run(), DataError);
}

// A results file that is a FIFO was counted among the files "not found".
TEST_F(EvalJobTest, AResultsFileThatIsAFifoIsRefusedByName) {
  fs::remove(File("perfect", "bear_front"));
  ASSERT_EQ(::mkfifo(File("perfect", "bear_front").c_str(), 0600), 0);
  try {
    EvalJob(Options({"perfect"})).Run();
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bear_front.txt: is a FIFO (named pipe), not a regular "
                                         "file; refused"),
              std::string::npos)
        << e.what();
  }
}

// An empty ground truth is warned about once, naming it; it was a warning
// per tracker naming the results file ("6 result lines for 0 frames").
TEST_F(EvalJobTest, AnEmptyGroundTruthIsNamedOnce) {
  test::WriteFile(dataset_ / "new_ex_occ4" / "new_ex_occ4.txt", "");
  WarningCapture capture;
  const EvalReport report = Run(Options({"perfect", "none"}));
  EXPECT_EQ(report.trackers[0].sequences[1].counts.frames, 0);
  EXPECT_EQ(report.trackers[0].all.Success(), 1.0);
  const auto warnings = capture.Warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("new_ex_occ4/new_ex_occ4.txt: no ground-truth frames"),
            std::string::npos)
      << warnings[0];
}

TEST_F(EvalJobTest, ResultsOfAnotherLengthAreCutWithAWarning) {
  std::string text = test::ReadFile(File("perfect", "bear_front"));
  std::string shorter;
  std::istringstream in(text);
  std::string line;
  for (int i = 0; i < 200 && std::getline(in, line); ++i) shorter += line + "\n";
  Write("short", "bear_front", shorter);
  // 300 lines for new_ex_occ4's 51.
  std::string longer = test::ReadFile(File("perfect", "new_ex_occ4"));
  for (int i = 51; i < 300; ++i) longer += "1,1,5,5\n";
  Write("short", "new_ex_occ4", longer);
  WarningCapture capture;
  const EvalReport report = Run(Options({"short"}));
  EXPECT_EQ(report.trackers[0].sequences[0].counts.frames, 200);
  EXPECT_EQ(report.trackers[0].sequences[1].counts.frames, kOccFrames);
  EXPECT_EQ(report.trackers[0].all.Success(), 1.0);
  const auto warnings = capture.Warnings();
  ASSERT_EQ(warnings.size(), 2u);
  for (const std::string& w : warnings) {
    EXPECT_NE(w.find(results_.string()), std::string::npos) << w;
  }
}

TEST_F(EvalJobTest, AMalformedLineNamesFileAndLine) {
  std::string text = test::ReadFile(File("perfect", "bear_front"));
  text.replace(text.find('\n') + 1, 0, "10,20,x,40\n");
  Write("broken", "bear_front", text);
  Write("broken", "new_ex_occ4", test::ReadFile(File("perfect", "new_ex_occ4")));
  try {
    EvalJob(Options({"broken"})).Run();
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), File("broken", "bear_front").string());
    EXPECT_EQ(e.line(), 2);
  }
}

TEST_F(EvalJobTest, ProgressReachesOneAndFalseCancels) {
  std::vector<double> fractions;
  std::optional<EvalReport> report =
      EvalJob(Options({"perfect", "none"})).Run([&](double f) {
        fractions.push_back(f);
        return true;
      });
  ASSERT_TRUE(report.has_value());
  ASSERT_FALSE(fractions.empty());
  for (std::size_t i = 1; i < fractions.size(); ++i)
    EXPECT_GE(fractions[i], fractions[i - 1]);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

  int calls = 0;
  report = EvalJob(Options({"perfect", "none"})).Run([&](double) {
    ++calls;
    return false;
  });
  EXPECT_FALSE(report.has_value());
  EXPECT_EQ(calls, 1);

  EvalJobOptions bad = Options({"perfect"});
  bad.evaluation.threshold = 2.0;
  EXPECT_FALSE(bad.Check());
  EXPECT_THROW(EvalJob(bad).Run(), std::invalid_argument);
}

TEST_F(EvalJobTest, JsonHasTheContractsFields) {
  const EvalReport report = Run(Options({"perfect", "third"}));
  const nlohmann::json doc = nlohmann::json::parse(ReportToJson(report, false));
  const nlohmann::json& perfect = doc.at("trackers").at("perfect");
  EXPECT_EQ(perfect.at("success_curve").size(), 101u);
  EXPECT_EQ(perfect.at("success").get<double>(), 1.0);
  EXPECT_EQ(perfect.at("auc").get<double>(), 1.0);
  EXPECT_EQ(perfect.at("type_errors").at("I").get<double>(), 0.0);
  EXPECT_EQ(perfect.at("type_errors").at("III").get<double>(), 0.0);
  EXPECT_EQ(perfect.at("categories").size(), 11u);
  EXPECT_EQ(perfect.at("categories").at("animal").get<double>(), 1.0);
  EXPECT_TRUE(perfect.at("categories").at("rigid").is_null());
  EXPECT_EQ(perfect.at("avg_rank").get<double>(), 1.0);
  EXPECT_EQ(perfect.at("sequences").at("bear_front").at("frames").get<int>(),
            kBearFrames);
  EXPECT_EQ(perfect.at("sequences").at("new_ex_occ4").at("success").get<double>(), 1.0);
  EXPECT_FALSE(perfect.at("sequences").at("bear_front").contains("overlaps"));
  const nlohmann::json& third = doc.at("trackers").at("third");
  EXPECT_DOUBLE_EQ(third.at("success_curve").at(34).get<double>(),
                   static_cast<double>(kAbsent) / kFrames);
  EXPECT_EQ(third.at("subsets").at("occlusion").at("frames").get<int>(), kFrames);
  EXPECT_FALSE(third.at("subsets").contains("rigid"));
  EXPECT_EQ(doc.at("options").at("comparison"), "at-least");

  const nlohmann::json framed = nlohmann::json::parse(ReportToJson(report, true));
  const auto& bear = framed.at("trackers").at("third").at("sequences").at("bear_front");
  EXPECT_EQ(bear.at("overlaps").size(), static_cast<std::size_t>(kBearFrames));
  EXPECT_EQ(bear.at("cases").get<std::string>().size(),
            static_cast<std::size_t>(kBearFrames));
  EXPECT_TRUE(bear.at("center_errors").at(40).is_null());  // frame 41 has no box

  // CSV: a header and one row per tracker / per tracker and sequence.
  const std::string table = CategoryTableCsv(report);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
  EXPECT_EQ(
      table.rfind("tracker,avg_rank,success,auc,type_i,type_ii,type_iii,frames,human", 0),
      0u);
  EXPECT_NE(table.find("\nperfect,1,1,1,0,0,0,332,1,1,,1,1,,1,1,,1,1,"),
            std::string::npos)
      << table;
  const std::string sequences = SequencesCsv(report);
  EXPECT_EQ(std::count(sequences.begin(), sequences.end(), '\n'), 5);
  EXPECT_NE(sequences.find("\nperfect,bear_front,281,1,1,0,0,0,0,0,"), std::string::npos)
      << sequences;
}

}  // namespace
}  // namespace rgbd::tracking
