#include "annotation/export.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/warning_capture.h"
#include "tracking/core/data_error.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;
using tracking::DataError;
using V = Visibility;

// Frames 0-5: visible, partly occluded, fully occluded, out of view, an
// unreviewed proposal with a box, visible again; frame 6 is not annotated.
AnnotationTrack SampleTrack() {
  AnnotationTrack track(7);
  track.Set(0, {Box{10, 20, 30, 40}, V::kVisible, Provenance::kManual, true});
  track.Set(1, {Box{12.5, 20, 28, 40}, V::kPartlyOccluded, Provenance::kManual, false});
  track.Set(2, {std::nullopt, V::kFullyOccluded, Provenance::kManual, false});
  track.Set(3, {std::nullopt, V::kOutOfView, Provenance::kAcceptedProposal, false});
  track.Set(
      4,
      {Box{40, 21, 30, 40}, V::kVisible, Provenance::kUnreviewedProposal, false, 0.75});
  track.Set(5, {Box{41, 22, 30, 40}, V::kVisible, Provenance::kInterpolated, false});
  return track;
}

std::string Read(const std::filesystem::path& file) { return test::ReadFile(file); }

TEST(ExportTest, FormatNamesParseIgnoringCase) {
  for (GroundTruthFormat format : AllGroundTruthFormats()) {
    EXPECT_EQ(ParseGroundTruthFormat(ToString(format)), format);
  }
  EXPECT_EQ(AllGroundTruthFormats().size(), 6u);
  EXPECT_EQ(ParseGroundTruthFormat("GOT10k"), GroundTruthFormat::kGot10k);
  EXPECT_EQ(ParseGroundTruthFormat(" Mot "), GroundTruthFormat::kMot);
  EXPECT_FALSE(ParseGroundTruthFormat("got-10k").has_value());
  EXPECT_FALSE(ParseGroundTruthFormat("").has_value());
}

TEST(ExportTest, PtbWritesNanRowsWithTheLastVisibleFrame) {
  test::TempDir dir;
  const auto files = ExportGroundTruth(
      SampleTrack(), GroundTruthFormat::kPtb, dir.path(), {false, "seq"});
  ASSERT_EQ(files, (std::vector<std::filesystem::path>{dir / "seq.txt"}));
  EXPECT_EQ(Read(dir / "seq.txt"),
            "10,20,30,40,1\n12.5,20,28,40,2\nNaN,NaN,NaN,NaN,2\nNaN,NaN,NaN,NaN,2\n"
            "40,21,30,40,5\n41,22,30,40,6\nNaN,NaN,NaN,NaN,6\n");
}

TEST(ExportTest, VotWritesTheThreeTagFiles) {
  test::TempDir dir;
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kVot, dir.path());
  EXPECT_EQ(Read(dir / "groundtruth.txt"),
            "10,20,30,40\n12.5,20,28,40\nnan,nan,nan,nan\nnan,nan,nan,nan\n40,21,30,40\n"
            "41,22,30,40\nnan,nan,nan,nan\n");
  EXPECT_EQ(Read(dir / "full-occlusion.tag"), "0\n0\n1\n0\n0\n0\n0\n");
  EXPECT_EQ(Read(dir / "partial-occlusion.tag"), "0\n1\n0\n0\n0\n0\n0\n");
  EXPECT_EQ(Read(dir / "out-of-frame.tag"), "0\n0\n0\n1\n0\n0\n0\n");
}

TEST(ExportTest, LasotWritesZeroBoxesAndCommaLines) {
  test::TempDir dir;
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kLasot, dir.path());
  EXPECT_EQ(Read(dir / "groundtruth.txt"),
            "10,20,30,40\n12.5,20,28,40\n0,0,0,0\n0,0,0,0\n40,21,30,40\n41,22,30,40\n0,0,"
            "0,0\n");
  EXPECT_EQ(Read(dir / "full_occlusion.txt"), "0,0,1,0,0,0,0\n");
  EXPECT_EQ(Read(dir / "out_of_view.txt"), "0,0,0,1,0,0,0\n");
}

TEST(ExportTest, Got10kWritesAbsenceAndCoverBins) {
  test::TempDir dir;
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kGot10k, dir.path());
  EXPECT_EQ(Read(dir / "absence.label"), "0\n0\n1\n1\n0\n0\n1\n");
  EXPECT_EQ(Read(dir / "cover.label"), "8\n4\n0\n0\n8\n8\n0\n");
  EXPECT_EQ(Read(dir / "groundtruth.txt").substr(0, 30),
            "10,20,30,40\n12.5,20,28,40\nNaN,");
}

TEST(ExportTest, MotWritesOnlyFramesWithABoxOneBased) {
  test::TempDir dir;
  ExportOptions options;
  options.mot_id = 3;
  options.mot_class = 7;
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kMot, dir.path(), options);
  EXPECT_EQ(Read(dir / "gt" / "gt.txt"),
            "1,3,10,20,30,40,1,7,1\n2,3,12.5,20,28,40,1,7,0.5\n5,3,40,21,30,40,1,7,1\n"
            "6,3,41,22,30,40,1,7,1\n");
}

TEST(ExportTest, CsvKeepsEverythingAndRoundTripsExactly) {
  test::TempDir dir;
  const AnnotationTrack track = SampleTrack();
  ExportGroundTruth(track, GroundTruthFormat::kCsv, dir / "seq");
  const std::string text = Read(dir / "seq" / "seq.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "frame,x,y,w,h,visibility,provenance,keyframe,confidence");
  EXPECT_NE(text.find("\n4,40,21,30,40,visible,unreviewed,0,0.75\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\n2,NaN,NaN,NaN,NaN,fully_occluded,manual,0,NaN\n"),
            std::string::npos);
  EXPECT_EQ(ImportGroundTruth(GroundTruthFormat::kCsv, dir / "seq"), track);
}

// What each format keeps of SampleTrack's visibilities on the way back
// (frame 6, not annotated, comes back as a frame without a box).
struct RoundTrip {
  GroundTruthFormat format;
  std::vector<V> visibilities;
};

TEST(ExportTest, ExportThenImportKeepsBoxesAndWhatTheFormatCanSayOfVisibility) {
  const RoundTrip cases[] = {
      {GroundTruthFormat::kPtb,
       {V::kVisible,
        V::kVisible,
        V::kFullyOccluded,
        V::kFullyOccluded,
        V::kVisible,
        V::kVisible,
        V::kFullyOccluded}},
      {GroundTruthFormat::kVot,
       {V::kVisible,
        V::kPartlyOccluded,
        V::kFullyOccluded,
        V::kOutOfView,
        V::kVisible,
        V::kVisible,
        V::kFullyOccluded}},
      {GroundTruthFormat::kLasot,
       {V::kVisible,
        V::kVisible,
        V::kFullyOccluded,
        V::kOutOfView,
        V::kVisible,
        V::kVisible,
        V::kFullyOccluded}},
      {GroundTruthFormat::kGot10k,
       {V::kVisible,
        V::kPartlyOccluded,
        V::kFullyOccluded,
        V::kFullyOccluded,
        V::kVisible,
        V::kVisible,
        V::kFullyOccluded}},
      {GroundTruthFormat::kMot,
       {V::kVisible,
        V::kPartlyOccluded,
        V::kFullyOccluded,
        V::kFullyOccluded,
        V::kVisible,
        V::kVisible,
        V::kFullyOccluded}},
  };
  const AnnotationTrack track = SampleTrack();
  for (const RoundTrip& c : cases) {
    SCOPED_TRACE(ToString(c.format));
    test::TempDir dir;
    ExportGroundTruth(track, c.format, dir / "seq");
    ImportOptions options;
    options.length = 7;
    const AnnotationTrack back = ImportGroundTruth(c.format, dir / "seq", options);
    ASSERT_EQ(back.Length(), 7);
    for (int i = 0; i < 7; ++i) {
      const bool had_box = track.At(i).box.has_value();
      EXPECT_EQ(back.At(i).box, track.At(i).box) << "frame " << i;
      EXPECT_EQ(back.At(i).visibility, c.visibilities[i]) << "frame " << i;
      EXPECT_EQ(back.At(i).provenance, Provenance::kManual) << "frame " << i;
      EXPECT_EQ(back.At(i).box.has_value(), had_box);
    }
  }
}

TEST(ExportTest, ConfirmedOnlyLeavesOutProposalsAndInterpolatedFrames) {
  test::TempDir dir;
  ExportOptions options;
  options.confirmed_only = true;
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kVot, dir.path(), options);
  EXPECT_EQ(
      Read(dir / "groundtruth.txt"),
      "10,20,30,40\n12.5,20,28,40\nnan,nan,nan,nan\nnan,nan,nan,nan\nnan,nan,nan,nan\n"
      "nan,nan,nan,nan\nnan,nan,nan,nan\n");
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kCsv, dir / "c", options);
  const AnnotationTrack back = ImportGroundTruth(GroundTruthFormat::kCsv, dir / "c");
  EXPECT_EQ(back.CountAnnotated(), 4);
  EXPECT_FALSE(back.At(4).IsAnnotated());
}

TEST(ExportTest, ExportLeavesNoTemporaryFiles) {
  test::TempDir dir;
  for (GroundTruthFormat format : AllGroundTruthFormats()) {
    const auto written = ExportGroundTruth(SampleTrack(), format, dir / ToString(format));
    EXPECT_EQ(written, GroundTruthFiles(format, dir / ToString(format)));
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(ExportTest, ImportPadsShortGroundTruthAndCutsLongOneWithAWarning) {
  test::TempDir dir;
  test::WriteFile(dir / "groundtruth.txt", "1,2,3,4\nnan,nan,nan,nan\n5,6,7,8\n");
  ImportOptions options;
  options.length = 5;
  const AnnotationTrack padded =
      ImportGroundTruth(GroundTruthFormat::kVot, dir.path(), options);
  EXPECT_EQ(padded.Length(), 5);
  EXPECT_EQ(padded.CountAnnotated(), 3);
  EXPECT_FALSE(padded.At(3).IsAnnotated());
  test::WarningCapture warnings;
  options.length = 2;
  const AnnotationTrack cut =
      ImportGroundTruth(GroundTruthFormat::kVot, dir.path(), options);
  EXPECT_EQ(cut.Length(), 2);
  ASSERT_EQ(warnings.Warnings().size(), 1u);
  EXPECT_NE(warnings.Warnings()[0].find("groundtruth.txt"), std::string::npos);
}

TEST(ExportTest, MotImportReadsOneObjectAndFillsFramesWithoutARow) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "gt");
  test::WriteFile(dir / "gt" / "gt.txt",
                  "1,1,10,10,5,5,1,1,1\n1,2,50,50,5,5,1,1,0.25\n4,2,52,50,5,5,1,1,1\n");
  EXPECT_THROW(ImportGroundTruth(GroundTruthFormat::kMot, dir.path()), DataError);
  ImportOptions options;
  options.mot_id = 2;
  const AnnotationTrack track =
      ImportGroundTruth(GroundTruthFormat::kMot, dir.path(), options);
  ASSERT_EQ(track.Length(), 4);
  EXPECT_EQ(track.At(0).visibility, V::kPartlyOccluded);
  EXPECT_EQ(*track.At(0).box, (Box{50, 50, 5, 5}));
  EXPECT_EQ(track.At(1).visibility, V::kFullyOccluded);
  EXPECT_EQ(track.At(1).provenance, Provenance::kManual);
  EXPECT_EQ(*track.At(3).box, (Box{52, 50, 5, 5}));
}

// seqinfo.ini's seqLength: the sample's last frame (7 of 7) has no box, so
// gt.txt alone would give 6 frames; the export's seqinfo.ini keeps the 7th.
TEST(ExportTest, MotSeqInfoKeepsTheAbsentFramesAfterTheLastBox) {
  test::TempDir dir;
  const AnnotationTrack track = SampleTrack();
  ASSERT_EQ(track.Length(), 7);
  ASSERT_FALSE(track.At(6).box);
  const auto files = ExportGroundTruth(track, GroundTruthFormat::kMot, dir / "seq");
  EXPECT_EQ(files, GroundTruthFiles(GroundTruthFormat::kMot, dir / "seq"));
  EXPECT_EQ(Read(dir / "seq" / "seqinfo.ini"), "[Sequence]\nname=seq\nseqLength=7\n");
  const AnnotationTrack back = ImportGroundTruth(GroundTruthFormat::kMot, dir / "seq");
  ASSERT_EQ(back.Length(), 7);
  EXPECT_FALSE(back.At(6).box);
  std::filesystem::remove(dir / "seq" / "seqinfo.ini");
  EXPECT_EQ(ImportGroundTruth(GroundTruthFormat::kMot, dir / "seq").Length(), 6);

  // A MOT sequence folder's own seqinfo.ini keeps its other keys; its
  // seqLength is replaced (or added under [Sequence]).
  const std::string mot = "[Sequence]\nname=MOT17-02\nimDir=img1\nframeRate=30\n"
                          "seqLength=600\nimWidth=1920\n";
  std::filesystem::create_directories(dir / "mot");
  test::WriteFile(dir / "mot" / "seqinfo.ini", mot);
  ExportGroundTruth(track, GroundTruthFormat::kMot, dir / "mot");
  EXPECT_EQ(Read(dir / "mot" / "seqinfo.ini"),
            "[Sequence]\nname=MOT17-02\nimDir=img1\nframeRate=30\nseqLength=7\n"
            "imWidth=1920\n");
  test::WriteFile(dir / "mot" / "seqinfo.ini", "[Sequence]\nimDir=img1\n");
  ExportGroundTruth(track, GroundTruthFormat::kMot, dir / "mot");
  EXPECT_EQ(Read(dir / "mot" / "seqinfo.ini"), "[Sequence]\nseqLength=7\nimDir=img1\n");

  // A seqLength that is not a number of frames is refused with its line.
  for (const char* bad : {"seqLength=abc", "seqLength=-3", "seqLength=99999999999",
                          "seqLength=2e9"}) {
    SCOPED_TRACE(bad);
    test::WriteFile(dir / "mot" / "seqinfo.ini", std::string("[Sequence]\n") + bad + "\n");
    try {
      ImportGroundTruth(GroundTruthFormat::kMot, dir / "mot");
      ADD_FAILURE() << "no error";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("seqinfo.ini:2"), std::string::npos) << e.what();
    }
  }
}

// Writes `text` to `dir/relative` and returns the DataError importing throws.
DataError ImportError(GroundTruthFormat format,
                      const test::TempDir& dir,
                      const std::string& relative,
                      const std::string& text) {
  std::filesystem::create_directories((dir / relative).parent_path());
  test::WriteFile(dir / relative, text);
  try {
    ImportGroundTruth(format, dir.path(), {-1, "seq", -1});
  } catch (const DataError& error) {
    return error;
  }
  ADD_FAILURE() << "no DataError for " << relative;
  return DataError("", "");
}

TEST(ExportTest, BadInputNamesTheFileAndLine) {
  struct Case {
    GroundTruthFormat format;
    std::string relative;
    std::string text;
    int line;
  };
  const Case cases[] = {
      {GroundTruthFormat::kLasot, "groundtruth.txt", "1,2,3,4\n1,2,3,4\n1,2,x,4\n", 3},
      {GroundTruthFormat::kLasot, "groundtruth.txt", "1,2,3,4\n1,2,0,4\n", 2},
      {GroundTruthFormat::kGot10k, "groundtruth.txt", "1,2,3,4\n1,2,3,4\n1,2,3\n", 3},
      {GroundTruthFormat::kMot, "gt/gt.txt", "1,1,1,1,5,5,1,1,1\n1,1,2,2,5,5,1,1,1\n", 2},
      {GroundTruthFormat::kMot, "gt/gt.txt", "0,1,1,1,5,5,1,1,1\n", 1},
      {GroundTruthFormat::kCsv, "seq.csv", "frame,x\n", 1},
      {GroundTruthFormat::kCsv,
       "seq.csv",
       "frame,x,y,w,h,visibility,provenance,keyframe,confidence\n0,1,2,3,4,seen,manual,0,"
       "NaN\n",
       2},
      {GroundTruthFormat::kCsv,
       "seq.csv",
       "frame,x,y,w,h,visibility,provenance,keyframe,confidence\n"
       "0,1,2,3,4,visible,manual,0,NaN\n0,1,2,3,4,visible,manual,0,NaN\n",
       3},
      {GroundTruthFormat::kCsv,
       "seq.csv",
       "frame,x,y,w,h,visibility,provenance,keyframe,confidence\n0,1,2,3,4,out_of_view,"
       "manual,0,NaN\n",
       2},
      {GroundTruthFormat::kPtb, "seq.txt", "1,2,3,4,1\n1,2,-3,4,2\n", 2},
  };
  for (const Case& c : cases) {
    test::TempDir dir;
    const DataError error = ImportError(c.format, dir, c.relative, c.text);
    EXPECT_EQ(error.file(), (dir / c.relative).string()) << c.text;
    EXPECT_EQ(error.line(), c.line) << c.text << " -> " << error.what();
  }
}

TEST(ExportTest, BadLabelFilesNameTheFileAndLine) {
  test::TempDir dir;
  test::WriteFile(dir / "groundtruth.txt", "1,2,3,4\n1,2,3,4\n");
  const DataError cover =
      ImportError(GroundTruthFormat::kGot10k, dir, "cover.label", "8\n9\n");
  EXPECT_EQ(cover.line(), 2);
  const DataError tag =
      ImportError(GroundTruthFormat::kVot, dir, "out-of-frame.tag", "0\n2\n");
  EXPECT_EQ(tag.file(), (dir / "out-of-frame.tag").string());
  EXPECT_EQ(tag.line(), 2);
  EXPECT_THROW(ImportGroundTruth(GroundTruthFormat::kPtb, dir / "absent"), DataError);
}

TEST(ExportTest, PtbFixturesImportAndExportByteForByte) {
  RGBD_REQUIRE_SHARED_DATA(data);
  for (const char* name : {"bear_front", "new_ex_occ4"}) {
    SCOPED_TRACE(name);
    const auto source = data / "ptb" / name;
    const AnnotationTrack track = ImportGroundTruth(GroundTruthFormat::kPtb, source);
    const auto boxes =
        tracking::ReadPtbGroundTruth(source / (std::string(name) + ".txt"));
    ASSERT_EQ(track.Length(), static_cast<int>(boxes.size()));
    EXPECT_EQ(track.Boxes(), boxes);
    test::TempDir out;
    ExportGroundTruth(track, GroundTruthFormat::kPtb, out / name);
    EXPECT_EQ(Read(out / name / (std::string(name) + ".txt")),
              Read(source / (std::string(name) + ".txt")));
  }
}

TEST(ExportTest, PtbFixtureWithOcclusionSurvivesTheRichFormats) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const AnnotationTrack track =
      ImportGroundTruth(GroundTruthFormat::kPtb, data / "ptb" / "new_ex_occ4");
  const auto boxes = track.Boxes();
  ASSERT_GT(std::count(boxes.begin(), boxes.end(), std::nullopt), 0);  // it has NaN rows
  for (GroundTruthFormat format : {GroundTruthFormat::kVot,
                                   GroundTruthFormat::kLasot,
                                   GroundTruthFormat::kGot10k,
                                   GroundTruthFormat::kMot,
                                   GroundTruthFormat::kCsv}) {
    SCOPED_TRACE(ToString(format));
    test::TempDir out;
    ExportGroundTruth(track, format, out / "new_ex_occ4");
    ImportOptions options;
    options.length = track.Length();
    EXPECT_EQ(ImportGroundTruth(format, out / "new_ex_occ4", options), track);
  }
}

TEST(ExportTest, DetectFindsTheFormatEachExportWrote) {
  test::TempDir dir;
  for (GroundTruthFormat format : AllGroundTruthFormats()) {
    SCOPED_TRACE(ToString(format));
    const auto folder = dir / ToString(format);
    EXPECT_FALSE(DetectGroundTruthFormat(folder).has_value());  // not there yet
    ExportGroundTruth(SampleTrack(), format, folder);
    EXPECT_EQ(DetectGroundTruthFormat(folder), format);
    // Under another sequence name, PTB's and CSV's files are not this sequence's.
    const bool named =
        format == GroundTruthFormat::kPtb || format == GroundTruthFormat::kCsv;
    EXPECT_EQ(DetectGroundTruthFormat(folder, "other").has_value(), !named);
  }
  // PTB's <name>.txt wins over a groundtruth.txt beside it, as the readers choose.
  ExportGroundTruth(SampleTrack(), GroundTruthFormat::kPtb, dir / "vot");
  EXPECT_EQ(DetectGroundTruthFormat(dir / "vot"), GroundTruthFormat::kPtb);
  EXPECT_EQ(DetectGroundTruthFormat(dir / "vot", "seq"), GroundTruthFormat::kVot);
}

}  // namespace
}  // namespace rgbd::annotation
