#include "annotation/annotation_io.h"
#include "annotation/annotation_location.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;
using tracking::DataError;

// One frame of every kind the file must keep apart.
AnnotationTrack MixedTrack() {
  AnnotationTrack track(6);
  track.Set(0, {Box{10, 20, 30, 40}, Visibility::kVisible, Provenance::kManual, true});
  track.Set(1,
            {Box{11.25, 20, 29.5, 40},
             Visibility::kPartlyOccluded,
             Provenance::kUnreviewedProposal,
             false,
             0.1 + 0.2});
  track.Set(2, {std::nullopt, Visibility::kFullyOccluded, Provenance::kManual, false});
  track.Set(
      3,
      {std::nullopt, Visibility::kOutOfView, Provenance::kAcceptedProposal, true, 0.25});
  track.Set(4,
            {Box{1e-3, 2, 3, 4}, Visibility::kVisible, Provenance::kInterpolated, false});
  return track;  // frame 5 is not annotated
}

// Writes `text` as a file and returns the DataError reading it throws.
DataError ReadError(const test::TempDir& dir, const std::string& text) {
  const auto file = dir / "bad.rgbdann";
  test::WriteFile(file, text);
  try {
    ReadAnnotation(file);
  } catch (const DataError& error) {
    return error;
  }
  ADD_FAILURE() << "no DataError for:\n" << text;
  return DataError("", "");
}

const char* const kHeader = "rgbdann 1\nlength 2\n";
const char* const kGoodFrame =
    "0 visibility=visible provenance=manual keyframe=0 box=1,2,3,4 confidence=none\n";

TEST(AnnotationIoTest, FileKeepsEveryFieldOfEveryFrameExactly) {
  test::TempDir dir;
  const AnnotationTrack track = MixedTrack();
  WriteAnnotation(dir / "seq.rgbdann", track);
  const AnnotationTrack read = ReadAnnotation(dir / "seq.rgbdann");
  ASSERT_EQ(read.Length(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(read.At(i), track.At(i)) << "frame " << i;
  EXPECT_EQ(read.At(1).confidence, 0.1 + 0.2);  // shortest round-trip text, not rounded
  EXPECT_FALSE(read.At(5).IsAnnotated());
}

TEST(AnnotationIoTest, TextFormatIsTheDocumentedOne) {
  AnnotationTrack track(2);
  track.Set(0, {Box{10, 20, 30, 40}, Visibility::kVisible, Provenance::kManual, true});
  track.Set(1,
            {Box{11, 20, 29, 40},
             Visibility::kPartlyOccluded,
             Provenance::kUnreviewedProposal,
             false,
             0.82});
  EXPECT_EQ(
      FormatAnnotation(track),
      "rgbdann 2\n"
      "length 2\n"
      "0 visibility=visible provenance=manual keyframe=1 box=10,20,30,40 "
      "confidence=none\n"
      "1 visibility=partly_occluded provenance=unreviewed keyframe=0 box=11,20,29,40 "
      "confidence=0.82\n");
}

TEST(AnnotationIoTest, KeysInAnyOrderCommentsAndBlankLinesAreAccepted) {
  const std::string text =
      "# saved by hand\nrgbdann 1\n\nlength 1\n"
      "0 box=none confidence=none keyframe=0 provenance=manual visibility=out_of_view\n";
  const AnnotationTrack track = ParseAnnotation(text, "x.rgbdann");
  EXPECT_EQ(track.At(0).visibility, Visibility::kOutOfView);
  EXPECT_FALSE(track.At(0).box.has_value());
}

TEST(AnnotationIoTest, TruncatedFileIsADataErrorSayingHowFarItGot) {
  test::TempDir dir;
  const DataError error = ReadError(dir, std::string(kHeader) + kGoodFrame);
  EXPECT_EQ(error.file(), (dir / "bad.rgbdann").string());
  EXPECT_NE(error.message().find("after 1 of 2 frames"), std::string::npos)
      << error.what();
}

TEST(AnnotationIoTest, BadFrameLinesNameTheFileAndLine) {
  test::TempDir dir;
  const std::string header = kHeader + std::string(kGoodFrame);
  struct Case {
    std::string line;
    std::string words;
  };
  const Case cases[] = {
      {"1 visibility=hidden provenance=manual keyframe=0 box=none confidence=none",
       "visibility"},
      {"1 visibility=fully_occluded provenance=manual keyframe=0 box=1,2,3,4 "
       "confidence=none",
       "fully occluded"},
      {"1 visibility=visible provenance=manual keyframe=0 box=none confidence=none",
       "without a box"},
      {"1 visibility=visible provenance=manual keyframe=2 box=1,2,3,4 confidence=none",
       "keyframe"},
      {"1 visibility=visible provenance=manual keyframe=0 box=1,2,3 confidence=none",
       "4"},
      {"1 visibility=visible provenance=manual keyframe=0 box=1,2,3,4", "confidence"},
      {"1 visibility=visible provenance=manual keyframe=0 box=1,2,3,4 confidence=x",
       "confidence"},
      {"1 visibility=visible provenance=manual keyframe=0 box=1,2,3,4 confidence=none "
       "flag=1",
       "unknown key"},
      {"2 visibility=visible provenance=manual keyframe=0 box=1,2,3,4 confidence=none",
       "expected frame 1"},
  };
  for (const Case& c : cases) {
    const DataError error = ReadError(dir, header + c.line + "\n");
    EXPECT_EQ(error.line(), 4) << c.line;
    EXPECT_EQ(error.file(), (dir / "bad.rgbdann").string());
    EXPECT_NE(std::string(error.what()).find(c.words), std::string::npos)
        << c.line << " -> " << error.what();
  }
}

TEST(AnnotationIoTest, NewerVersionsAndOtherFilesAreRefusedOnLineOne) {
  test::TempDir dir;
  const DataError newer = ReadError(dir, "rgbdann 3\nlength 0\n");
  EXPECT_EQ(newer.line(), 1);
  EXPECT_NE(newer.message().find("version 3"), std::string::npos);
  EXPECT_NE(newer.message().find("reads up to 2"), std::string::npos);
  const DataError other = ReadError(dir, "178,162,121,156,1\n");
  EXPECT_EQ(other.line(), 1);
  const DataError extra =
      ReadError(dir, std::string("rgbdann 1\nlength 1\n") + kGoodFrame + kGoodFrame);
  EXPECT_EQ(extra.line(), 4);
  const DataError huge = ReadError(dir, "rgbdann 1\nlength 99999999999\n");
  EXPECT_EQ(huge.line(), 2);  // refused before allocating
  const DataError short_file = ReadError(dir, "rgbdann 1\nlength 5000000\n");
  EXPECT_NE(short_file.message().find("after 0 of 5000000"), std::string::npos);
}

TEST(AnnotationIoTest, ReviewFlagsRoundTripWithTheirStatusAndMessage) {
  test::TempDir dir;
  const std::vector<ReviewFlag> flags = {
      {4, FlagKind::kSizeSpike, "width 2.00x the neighbours' median (40 vs 20)",
       FlagStatus::kDismissed},
      {0, FlagKind::kInconsistent, "tagged fully occluded but annotated with a box",
       FlagStatus::kOpen},
      {1, FlagKind::kMissingDepth, "12% of the box has depth\nsecond line", FlagStatus::kResolved}};
  WriteAnnotation(dir / "seq.rgbdann", MixedTrack(), flags);
  const AnnotationFile read = ReadAnnotationFile(dir / "seq.rgbdann");
  EXPECT_EQ(read.track, MixedTrack());
  ASSERT_EQ(read.flags.size(), 3u);
  EXPECT_EQ(read.flags[0], flags[0]);
  EXPECT_EQ(read.flags[1], flags[1]);
  // A message stays on its line.
  EXPECT_EQ(read.flags[2].message, "12% of the box has depth second line");
  EXPECT_EQ(read.flags[2].status, FlagStatus::kResolved);
  const std::string text = FormatAnnotation(MixedTrack(), {flags[0]});
  EXPECT_NE(text.find("\nflag frame=4 kind=size_spike status=dismissed message=width 2.00x"),
            std::string::npos)
      << text;
  EXPECT_THROW(FormatAnnotation(AnnotationTrack(2), {flags[0]}), std::invalid_argument);
}

TEST(AnnotationIoTest, ProjectionFlagsRoundTripAndOlderKindsStillRead) {
  test::TempDir dir;
  const std::vector<ReviewFlag> flags = {
      {0, FlagKind::kProjectionDepth, "40 % of the projected points with depth lie in front",
       FlagStatus::kOpen},
      {1, FlagKind::kFastCamera, "the camera turned 4.0 degrees", FlagStatus::kDismissed}};
  WriteAnnotation(dir / "seq.rgbdann", MixedTrack(), flags);
  EXPECT_EQ(ReadAnnotationFile(dir / "seq.rgbdann").flags, flags);
  const std::string text = FormatAnnotation(MixedTrack(), flags);
  EXPECT_NE(text.find("kind=projection_depth status=open"), std::string::npos) << text;
  EXPECT_NE(text.find("kind=fast_camera status=dismissed"), std::string::npos) << text;
  // A file written before these kinds existed reads as it did.
  const AnnotationFile old = ParseAnnotationFile(
      std::string("rgbdann 2\nlength 1\n") + kGoodFrame +
          "flag frame=0 kind=depth_disagreement status=open message=x\n",
      "old.rgbdann");
  ASSERT_EQ(old.flags.size(), 1u);
  EXPECT_EQ(old.flags[0].kind, FlagKind::kDepthDisagreement);
}

TEST(AnnotationIoTest, VersionOneFilesStillReadWithoutFlags) {
  const AnnotationFile read = ParseAnnotationFile(
      std::string("rgbdann 1\nlength 1\n") + kGoodFrame, "old.rgbdann");
  EXPECT_EQ(read.track.Length(), 1);
  EXPECT_TRUE(read.flags.empty());
}

TEST(AnnotationIoTest, BadFlagLinesNameTheFileAndLine) {
  test::TempDir dir;
  const std::string header = std::string("rgbdann 2\nlength 1\n") + kGoodFrame;
  struct Case {
    std::string line;
    std::string words;
  };
  const Case cases[] = {
      {"flag frame=0 kind=size_spike status=open", "missing key \"message\""},
      {"flag frame=0 kind=blurry status=open message=x", "unknown kind \"blurry\""},
      {"flag frame=0 kind=size_spike status=maybe message=x", "unknown status \"maybe\""},
      {"flag frame=3 kind=size_spike status=open message=x", "frame 3 is not a frame"},
      {"flag frame=0.5 kind=size_spike status=open message=x", "not a frame"},
      {"flag kind=size_spike status=open message=x", "missing key \"frame\""},
      {"flag frame=0 kind=size_spike status=open colour=red message=x", "unknown key"},
      {"flag frame=0 kind=size_spike status=open status=open message=x", "given twice"},
  };
  for (const Case& c : cases) {
    const DataError error = ReadError(dir, header + c.line + "\n");
    EXPECT_EQ(error.line(), 4) << c.line;
    EXPECT_EQ(error.file(), (dir / "bad.rgbdann").string());
    EXPECT_NE(std::string(error.what()).find(c.words), std::string::npos)
        << c.line << " -> " << error.what();
  }
  // Flags in a version 1 file: that file was not written by this format.
  const DataError old = ReadError(
      dir, std::string("rgbdann 1\nlength 1\n") + kGoodFrame +
               "flag frame=0 kind=size_spike status=open message=x\n");
  EXPECT_EQ(old.line(), 4);
  EXPECT_NE(old.message().find("version 2"), std::string::npos) << old.what();
  // A frame line after the flags is not a flag.
  const DataError late = ReadError(
      dir, header + "flag frame=0 kind=size_spike status=open message=x\n" + kGoodFrame);
  EXPECT_EQ(late.line(), 5);
  EXPECT_NE(late.message().find("expected a \"flag\" line"), std::string::npos) << late.what();
}

TEST(AnnotationIoTest, AtomicWriteReplacesTheFileAndLeavesNoTemporaryFile) {
  test::TempDir dir;
  const auto file = dir / "seq.rgbdann";
  WriteAnnotation(file, AnnotationTrack(3));
  WriteAnnotation(file, MixedTrack());
  EXPECT_EQ(ReadAnnotation(file).Length(), 6);
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "seq.rgbdann");
  }
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(WriteAnnotation(dir / "missing" / "seq.rgbdann", MixedTrack()), DataError);
}

TEST(AnnotationIoTest, TokensRoundTripAndUnknownOnesAreNone) {
  for (Visibility v : {Visibility::kVisible,
                       Visibility::kPartlyOccluded,
                       Visibility::kFullyOccluded,
                       Visibility::kOutOfView}) {
    EXPECT_EQ(ParseVisibility(ToToken(v)), v);
  }
  for (Provenance p : {Provenance::kNone,
                       Provenance::kManual,
                       Provenance::kAcceptedProposal,
                       Provenance::kUnreviewedProposal,
                       Provenance::kInterpolated}) {
    EXPECT_EQ(ParseProvenance(ToToken(p)), p);
  }
  EXPECT_FALSE(ParseVisibility("partly occluded").has_value());
  EXPECT_FALSE(ParseProvenance("Manual").has_value());
}

}  // namespace
}  // namespace rgbd::annotation

namespace rgbd::annotation {
namespace {

TEST(AnnotationLocationTest, BesideAWritableSequenceElseInTheUsersDataFolder) {
  test::TempDir home;
  const std::filesystem::path dir = home / "ro" / "bear";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(AnnotationFileFor(dir, "bear", true, home / "data"), dir / "bear.rgbdann");
  const std::filesystem::path kept = AnnotationFileFor(dir, "bear", false, home / "data");
  EXPECT_EQ(kept.filename(), "bear.rgbdann");
  EXPECT_EQ(kept.parent_path().parent_path(), home / "data" / "rgbdtrack" / "annotations");
  const std::string folder = kept.parent_path().filename().string();
  ASSERT_EQ(folder.size(), std::string("bear-").size() + 16) << folder;
  EXPECT_EQ(folder.rfind("bear-", 0), 0u) << folder;
  // The same folder, however named, gives the same file; another folder
  // with a sequence of the same name, another one.
  EXPECT_EQ(AnnotationFileFor(home / "ro" / "." / "bear", "bear", false, home / "data"), kept);
  std::filesystem::create_directories(home / "other" / "bear");
  EXPECT_NE(AnnotationFileFor(home / "other" / "bear", "bear", false, home / "data"), kept);
}

TEST(AnnotationLocationTest, UserDataHomeAndWritableFolders) {
  const char* saved = std::getenv("XDG_DATA_HOME");
  const std::string restore = saved ? saved : "";
  setenv("XDG_DATA_HOME", "/somewhere/data", 1);
  EXPECT_EQ(UserDataHome(), std::filesystem::path("/somewhere/data"));
  setenv("XDG_DATA_HOME", "relative/is/ignored", 1);
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') {
    EXPECT_EQ(UserDataHome(), std::filesystem::path(home) / ".local" / "share");
  }
  if (saved) {
    setenv("XDG_DATA_HOME", restore.c_str(), 1);
  } else {
    unsetenv("XDG_DATA_HOME");
  }
  test::TempDir dir;
  EXPECT_TRUE(IsWritableFolder(dir.path()));
  EXPECT_FALSE(IsWritableFolder(dir / "missing"));
}

}  // namespace
}  // namespace rgbd::annotation
