// `rgbdtrack convert` on the real binary: every format round-trips the boxes
// and states through the command (export, then import), byte for byte where
// the format allows; existing files and the input are never overwritten
// without --force; bad input names the file and line.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "annotation/annotation_io.h"
#include "annotation/export.h"
#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/vot_format.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd {
namespace {

namespace fs = std::filesystem;
using annotation::AnnotationTrack;
using annotation::FrameAnnotation;
using annotation::GroundTruthFormat;
using annotation::Provenance;
using annotation::Visibility;
using test::CommandRun;
using test::RunRgbdtrack;
using tracking::Box;

constexpr int kFrames = 60;

std::string Name(GroundTruthFormat format) { return annotation::ToString(format); }

// Every file under `dir` (relative path -> contents).
std::vector<std::pair<std::string, std::string>> Files(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files.emplace_back(entry.path().lexically_relative(dir).string(),
                         test::ReadFile(entry.path()));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

int CountNoBox(const AnnotationTrack& track) {
  const auto boxes = track.Boxes();
  return static_cast<int>(std::count(boxes.begin(), boxes.end(), std::nullopt));
}

// A .rgbdann with every state: what each format keeps of it is below.
AnnotationTrack RichTrack() {
  AnnotationTrack track(7);
  track.Set(0, {Box{10, 20, 30, 40}, Visibility::kVisible, Provenance::kManual, true});
  track.Set(1, {Box{12.5, 20, 28, 40}, Visibility::kPartlyOccluded, Provenance::kManual});
  track.Set(2, {std::nullopt, Visibility::kFullyOccluded, Provenance::kManual});
  track.Set(3, {std::nullopt, Visibility::kOutOfView, Provenance::kAcceptedProposal});
  track.Set(4,
            {Box{40.25, 21, 30, 40},
             Visibility::kVisible,
             Provenance::kUnreviewedProposal,
             false,
             0.75});
  track.Set(
      5, {Box{41, 22, 30.5, 40}, Visibility::kPartlyOccluded, Provenance::kInterpolated});
  track.Set(6, {std::nullopt, Visibility::kOutOfView, Provenance::kManual, true});
  return track;
}

// The visibility a format writes and reads back (DESIGN.md section 3: PTB has
// boxes only; LaSOT has no partial occlusion; GOT-10k and MOT say "absent"
// and not why).
Visibility KeptVisibility(GroundTruthFormat format, Visibility v) {
  const bool box = annotation::HasBox(v);
  switch (format) {
    case GroundTruthFormat::kPtb:
      return box ? Visibility::kVisible : Visibility::kFullyOccluded;
    case GroundTruthFormat::kLasot:
      return box ? Visibility::kVisible : v;
    case GroundTruthFormat::kGot10k:
    case GroundTruthFormat::kMot:
      return box ? v : Visibility::kFullyOccluded;
    case GroundTruthFormat::kVot:
    case GroundTruthFormat::kCsv:
      return v;
  }
  return v;
}

class ConvertCommandTest : public ::testing::Test {
 protected:
  // Two small synthetic PTB sequences: "occluded" (the target fully hidden
  // behind a tall object for a few frames: NaN rows) and "walk" (never
  // hidden), and a manifest.
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_convert_cli");
    std::vector<tracking::ManifestEntry> manifest;
    for (const auto& [name, occluded] :
         std::vector<std::pair<std::string, bool>>{{"occluded", true}, {"walk", false}}) {
      // The occlusion is centred on frame 20 and lasts 6 frames (as the
      // tune tests' split).
      tracking::SynthSpec spec = tracking::testing::WalkBehind(
          occluded ? tracking::SynthOcclusion::kFull : tracking::SynthOcclusion::kNone,
          40);
      spec.name = name;
      spec.seed = occluded ? 1 : 3;
      spec.occlusion_frames = 6;
      spec.num_frames = kFrames;
      ASSERT_TRUE(tracking::WriteSynthSequence(spec, Dataset() / name));
      manifest.push_back({name, {"human", occluded ? "occlusion" : "no_occlusion"}});
    }
    tracking::WriteManifest(Dataset() / "manifest.json", manifest);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path Dataset() { return dir_->path() / "dataset"; }
  static fs::path Sequence(const std::string& name) { return Dataset() / name; }
  static fs::path GroundTruth(const std::string& name) {
    return Sequence(name) / (name + ".txt");
  }

  static CommandRun Convert(const std::string& args) {
    return RunRgbdtrack("convert " + args);
  }

  static test::TempDir* dir_;
  test::TempDir out_{"rgbdtrack_convert_cli_out"};
};

test::TempDir* ConvertCommandTest::dir_ = nullptr;

TEST_F(ConvertCommandTest, TheSyntheticSequenceHasOcclusionToKeep) {
  const AnnotationTrack truth =
      annotation::ImportGroundTruth(GroundTruthFormat::kPtb, Sequence("occluded"));
  EXPECT_EQ(truth.Length(), kFrames);
  EXPECT_GE(CountNoBox(truth), 6);  // the NaN rows the round trips must keep
  EXPECT_TRUE(truth.At(kFrames - 1).box.has_value());  // after them, a box again
}

// PTB -> FORMAT (checked by reading it back), FORMAT -> FORMAT (the same
// bytes) and FORMAT -> PTB (the original bytes), all through the command.
TEST_F(ConvertCommandTest, EveryFormatRoundTripsTheSequencesBoxesAndStates) {
  for (const std::string seq : {"occluded"}) {
    const AnnotationTrack truth =
        annotation::ImportGroundTruth(GroundTruthFormat::kPtb, Sequence(seq));
    for (GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
      SCOPED_TRACE(seq + " as " + Name(format));
      const fs::path there = out_ / Name(format) / seq;
      CommandRun run = Convert("--sequence " + Sequence(seq).string() + " --to " +
                               Name(format) + " --out " + there.string());
      ASSERT_EQ(run.status, 0) << run.output;
      EXPECT_NE(run.out.find("from ptb; " + std::to_string(kFrames) + " frames, " +
                             std::to_string(kFrames - CountNoBox(truth)) + " with a box"),
                std::string::npos)
          << run.out;
      annotation::ImportOptions options;
      options.length = kFrames;
      EXPECT_EQ(annotation::ImportGroundTruth(format, there, options), truth);

      // The format read back (found from the files) and written again.
      const fs::path again = out_ / ("again_" + Name(format)) / seq;
      run = Convert("--sequence " + there.string() + " --to " + Name(format) + " --out " +
                    again.string());
      ASSERT_EQ(run.status, 0) << run.output;
      EXPECT_NE(run.out.find("from " + Name(format)), std::string::npos) << run.out;
      EXPECT_EQ(Files(again), Files(there));

      const fs::path back = out_ / ("back_" + Name(format)) / seq;
      run = Convert("--sequence " + there.string() + " --from " + Name(format) +
                    " --to ptb --out " + back.string() + " --length " +
                    std::to_string(kFrames));
      ASSERT_EQ(run.status, 0) << run.output;
      EXPECT_EQ(test::ReadFile(back / (seq + ".txt")), test::ReadFile(GroundTruth(seq)));
    }
  }
}

TEST_F(ConvertCommandTest, AnnotationFileKeepsWhatEachFormatCanSay) {
  const AnnotationTrack rich = RichTrack();
  const fs::path file = out_ / "seq.rgbdann";
  annotation::WriteAnnotation(file, rich);
  for (GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
    SCOPED_TRACE(Name(format));
    const fs::path there = out_ / Name(format);
    const CommandRun run = Convert("--annotation " + file.string() + " --to " +
                                   Name(format) + " --out " + there.string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.out.find("from rgbdann; 7 frames, 4 with a box"), std::string::npos)
        << run.out;
    // Named after the .rgbdann, not the output folder.
    EXPECT_EQ(annotation::DetectGroundTruthFormat(there, "seq"), format);
    annotation::ImportOptions options;
    options.length = rich.Length();
    options.sequence_name = "seq";
    const AnnotationTrack read = annotation::ImportGroundTruth(format, there, options);
    if (format == GroundTruthFormat::kCsv) {
      EXPECT_EQ(read, rich);  // everything
      continue;
    }
    ASSERT_EQ(read.Length(), rich.Length());
    for (int i = 0; i < rich.Length(); ++i) {
      EXPECT_EQ(read.At(i).box, rich.At(i).box) << "frame " << i;
      EXPECT_EQ(read.At(i).visibility, KeptVisibility(format, rich.At(i).visibility))
          << "frame " << i;
      EXPECT_EQ(read.At(i).provenance, Provenance::kManual) << "frame " << i;
    }
  }
  // MOT's last frame has no row: seqinfo.ini's seqLength keeps it (7
  // frames); without that file the track ends at frame 6 (1-based), its
  // last box, unless --length says otherwise.
  CommandRun run = Convert("--input " + (out_ / "mot" / "gt" / "gt.txt").string() +
                           " --from mot --to csv --out " + (out_ / "mot_csv").string() +
                           " --name seq");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(annotation::ImportGroundTruth(
                GroundTruthFormat::kCsv, out_ / "mot_csv", {-1, "seq"})
                .Length(),
            7);
  fs::remove(out_ / "mot" / "seqinfo.ini");
  run = Convert("--input " + (out_ / "mot" / "gt" / "gt.txt").string() +
                " --from mot --to csv --out " + (out_ / "mot_csv6").string() + " --name seq");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(annotation::ImportGroundTruth(
                GroundTruthFormat::kCsv, out_ / "mot_csv6", {-1, "seq"})
                .Length(),
            6);
}

TEST_F(ConvertCommandTest, ConfirmedOnlyLeavesOutProposals) {
  const fs::path file = out_ / "seq.rgbdann";
  annotation::WriteAnnotation(file, RichTrack());
  const CommandRun run =
      Convert("--annotation " + file.string() + " --to vot --confirmed-only --out " +
              out_.path().string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("7 frames, 2 with a box"), std::string::npos) << run.out;
  const auto boxes = tracking::ReadVotGroundTruth(out_ / "groundtruth.txt");
  ASSERT_EQ(boxes.size(), 7u);
  EXPECT_EQ(boxes[0], (Box{10, 20, 30, 40}));
  EXPECT_FALSE(boxes[4].has_value());  // the unreviewed proposal
  EXPECT_FALSE(boxes[5].has_value());  // interpolated
}

TEST_F(ConvertCommandTest, DatasetConvertsEverySequenceAndRoundTrips) {
  const fs::path vot = out_ / "vot";
  CommandRun run = Convert("--dataset " + Dataset().string() + " --to vot --out " +
                           vot.string() + " --threads 2");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("converted 2 of 2 sequences to vot in " + vot.string() +
                         " (from ptb 2; " + std::to_string(2 * kFrames) + " frames"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("convert to vot done"), std::string::npos) << run.err;
  for (const std::string seq : {"occluded", "walk"}) {
    EXPECT_EQ(tracking::ReadVotGroundTruth(vot / seq / "groundtruth.txt"),
              tracking::ReadPtbGroundTruth(GroundTruth(seq)));
  }
  // The output is a dataset with the input's categories.
  EXPECT_EQ(tracking::ReadManifest(vot / "manifest.json"),
            tracking::ReadManifest(Dataset() / "manifest.json"));

  // Back to PTB, from the VOT files found in each folder: the original bytes.
  const fs::path ptb = out_ / "ptb";
  run = Convert("--dataset " + vot.string() + " --to ptb --out " + ptb.string());
  ASSERT_EQ(run.status, 0) << run.output;
  for (const std::string seq : {"occluded", "walk"}) {
    EXPECT_EQ(test::ReadFile(ptb / seq / (seq + ".txt")),
              test::ReadFile(GroundTruth(seq)));
  }
}

TEST_F(ConvertCommandTest, RefusesToOverwriteWithoutForce) {
  const std::string args = "--sequence " + Sequence("walk").string() +
                           " --to lasot --out " + out_.path().string();
  ASSERT_EQ(Convert(args).status, 0);
  const fs::path tag = out_ / "out_of_view.txt";
  test::WriteFile(tag, "edited\n");
  CommandRun run = Convert(args);
  EXPECT_NE(run.status, 0);
  EXPECT_NE(
      run.err.find(" exists (and 2 more); nothing was written (--force overwrites)"),
      std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find((out_ / "groundtruth.txt").string()), std::string::npos)
      << run.err;
  EXPECT_EQ(test::ReadFile(tag), "edited\n");
  run = Convert(args + " --force");
  ASSERT_EQ(run.status, 0) << run.output;
  // Overwritten: "walk" is never out of view.
  std::string zeros = "0";
  for (int i = 1; i < kFrames; ++i) zeros += ",0";
  EXPECT_EQ(test::ReadFile(tag), zeros + "\n");
}

TEST_F(ConvertCommandTest, DatasetRefusesBeforeWritingAnything) {
  const fs::path out = out_ / "vot";
  fs::create_directories(out / "walk");
  test::WriteFile(out / "walk" / "partial-occlusion.tag", "mine\n");
  const CommandRun run =
      Convert("--dataset " + Dataset().string() + " --to vot --out " + out.string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find((out / "walk" / "partial-occlusion.tag").string() + ": exists;"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(out / "occluded"));  // the other sequence too
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
  EXPECT_EQ(test::ReadFile(out / "walk" / "partial-occlusion.tag"), "mine\n");
}

TEST_F(ConvertCommandTest, NeverOverwritesTheInputEvenWithForce) {
  const fs::path copy = out_ / "walk";
  fs::create_directories(copy);
  fs::copy_file(GroundTruth("walk"), copy / "walk.txt");
  const std::string before = test::ReadFile(copy / "walk.txt");
  const CommandRun run = Convert("--sequence " + copy.string() + " --to ptb --out " +
                                 copy.string() + " --force");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find((copy / "walk.txt").string() +
                         ": is the input ground truth; refusing to overwrite it"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(test::ReadFile(copy / "walk.txt"), before);
  // Another format beside it is fine.
  ASSERT_EQ(
      Convert("--sequence " + copy.string() + " --to vot --out " + copy.string()).status,
      0);
  EXPECT_EQ(test::ReadFile(copy / "walk.txt"), before);
  EXPECT_TRUE(fs::exists(copy / "groundtruth.txt"));
}

TEST_F(ConvertCommandTest, RefusesToWriteThroughASymlinkOutOfTheOutputFolder) {
  const fs::path elsewhere = out_ / "elsewhere";
  fs::create_directories(elsewhere);
  fs::create_directories(out_ / "out");
  fs::create_symlink(elsewhere, out_ / "out" / "walk");
  const CommandRun run = Convert("--dataset " + Dataset().string() + " --to csv --out " +
                                 (out_ / "out").string() + " --force");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("lies outside the output folder"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_empty(elsewhere));
}

TEST_F(ConvertCommandTest, BadInputNamesTheFileAndLine) {
  const fs::path seq = out_ / "bad";
  fs::create_directories(seq);
  test::WriteFile(seq / "bad.txt", "1,2,3,4,1\n1,2,3,4,2\n5,6,seven,8,3\n");
  CommandRun run =
      Convert("--sequence " + seq.string() + " --to vot --out " + (out_ / "o").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("rgbdtrack: error: " + (seq / "bad.txt").string() + ":3: "),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(out_ / "o"));

  // A folder without ground truth.
  run = Convert("--sequence " + out_.path().string() + " --to vot --out " +
                (out_ / "o").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("no ground truth"), std::string::npos) << run.err;

  // Usage errors: one message, non-zero.
  run = Convert("--sequence " + seq.string() + " --to pascal --out " +
                (out_ / "o").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("\"pascal\" is none of ptb, vot, lasot, got10k, mot, csv"),
            std::string::npos)
      << run.output;
  run = Convert("--to vot --out " + (out_ / "o").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("give exactly one of them"), std::string::npos) << run.output;
  run = Convert("--input " + (seq / "bad.txt").string() + " --from vot --to csv --out " +
                (out_ / "o").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("is not named as vot names its ground truth (groundtruth.txt)"),
            std::string::npos)
      << run.err;
}

TEST_F(ConvertCommandTest, OneBadSequenceInADatasetLeavesTheOthersConverted) {
  const fs::path dataset = out_ / "dataset";
  fs::create_directories(dataset / "good");
  fs::create_directories(dataset / "bad");
  fs::copy_file(GroundTruth("walk"), dataset / "good" / "good.txt");
  test::WriteFile(dataset / "bad" / "groundtruth.txt", "1,2,3,4\n1,2,0,4\n");
  const fs::path out = out_ / "out";
  const CommandRun run =
      Convert("--dataset " + dataset.string() + " --to mot --out " + out.string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("rgbdtrack: error: bad: " +
                         (dataset / "bad" / "groundtruth.txt").string() + ":2: "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.out.find("converted 1 of 2 sequences to mot"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("; 1 failed"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out / "good" / "gt" / "gt.txt"));
  EXPECT_FALSE(fs::exists(out / "bad"));
  ASSERT_EQ(tracking::ReadManifest(out / "manifest.json").size(), 1u);
  EXPECT_EQ(tracking::ReadManifest(out / "manifest.json")[0].name, "good");
}

// The real PTB ground truth (../shared/data/ptb, read as a dataset: its two
// sequence folders): PTB -> FORMAT -> PTB gives the files' own bytes, FORMAT
// -> FORMAT the same bytes.
TEST_F(ConvertCommandTest, RealPtbGroundTruthRoundTripsByteForByte) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::vector<std::string> sequences = {"bear_front", "new_ex_occ4"};
  int rows = 0;
  for (const std::string& seq : sequences) {
    const std::string text = test::ReadFile(data / "ptb" / seq / (seq + ".txt"));
    ASSERT_FALSE(text.empty()) << seq;
    rows += static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }
  ASSERT_EQ(rows, 281 + 51);
  for (GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
    SCOPED_TRACE(Name(format));
    const fs::path there = out_ / Name(format);
    CommandRun run = Convert("--dataset " + (data / "ptb").string() + " --to " +
                             Name(format) + " --out " + there.string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.out.find("converted 2 of 2 sequences to " + Name(format) + " in " +
                           there.string() + " (from ptb 2; " + std::to_string(rows) +
                           " frames"),
              std::string::npos)
        << run.out;
    const fs::path again = out_ / ("again_" + Name(format));
    run = Convert("--dataset " + there.string() + " --to " + Name(format) + " --out " +
                  again.string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(Files(again), Files(there));
    const fs::path back = out_ / ("back_" + Name(format));
    run = Convert("--dataset " + there.string() + " --to ptb --out " + back.string());
    ASSERT_EQ(run.status, 0) << run.output;
    for (const std::string& seq : sequences) {
      EXPECT_EQ(test::ReadFile(back / seq / (seq + ".txt")),
                test::ReadFile(data / "ptb" / seq / (seq + ".txt")))
          << seq;
    }
  }
}

// MOT has no rows for frames without a box: in a sequence folder, the
// frames on disk give the length.
TEST_F(ConvertCommandTest, MotTakesTheLengthFromTheSequenceFolder) {
  const fs::path seq = out_ / "occluded";
  fs::copy(Sequence("occluded"), seq, fs::copy_options::recursive);
  fs::remove(seq / "occluded.txt");
  fs::create_directories(seq / "gt");
  test::WriteFile(seq / "gt" / "gt.txt",
                  "1,1,10,20,30,40,1,1,1\n3,1,11,20,30,40,1,1,0.25\n");
  const CommandRun run = Convert("--sequence " + seq.string() + " --to vot --out " +
                                 (out_ / "vot").string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(
      run.out.find("from mot; " + std::to_string(kFrames) + " frames, 2 with a box"),
      std::string::npos)
      << run.out;
  const auto boxes = tracking::ReadVotGroundTruth(out_ / "vot" / "groundtruth.txt");
  ASSERT_EQ(static_cast<int>(boxes.size()), kFrames);
  EXPECT_EQ(boxes[2], (Box{11, 20, 30, 40}));
  EXPECT_FALSE(boxes[1].has_value());
  EXPECT_EQ(test::ReadFile(out_ / "vot" / "partial-occlusion.tag").substr(0, 6),
            "0\n0\n1\n");
}

}  // namespace
}  // namespace rgbd
