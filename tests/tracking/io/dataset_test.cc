// Dataset folders, manifests (JSON and CSV), ground truth without frames,
// target speed, and results files with confidences.
#include "tests/warning_capture.h"
#include "tracking/io/dataset.h"

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/vot_format.h"

namespace rgbd::tracking {
namespace {

namespace fs = std::filesystem;

using test::WarningCapture;

// Runs `f`, expecting a DataError whose file ends with `file` (and whose
// line is `line` when given).
template <typename F>
void ExpectDataError(F f, const std::string& file, int line = -1) {
  try {
    f();
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    const std::string got = e.file();
    EXPECT_GE(got.size(), file.size()) << e.what();
    if (got.size() >= file.size()) {
      EXPECT_EQ(got.substr(got.size() - file.size()), file) << e.what();
    }
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

// A sequence folder holding only a PTB ground truth.
void MakePtbSequence(const fs::path& dir, const std::vector<MaybeBox>& truth) {
  fs::create_directories(dir);
  WritePtbGroundTruth(dir / (dir.filename().string() + ".txt"), truth);
}

TEST(DatasetTest, ReadsAJsonManifestAndNormalisesItsWords) {
  test::TempDir dir;
  test::WriteFile(dir / "m.json", R"({"sequences": [
      {"name": "bear", "categories": ["Animal", "large", "No-Occlusion", "active", "large"]},
      {"name": "face", "categories": ["rigid", "occlusion", "wobbly"]},
      {"name": "bare"}]})");
  WarningCapture capture;
  const std::vector<ManifestEntry> entries = ReadManifest(dir / "m.json");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "bear");
  EXPECT_EQ(entries[0].categories,
            (std::vector<std::string>{"animal", "large", "no_occlusion", "active"}));
  // An unknown word is kept, with one warning naming the file and the word.
  EXPECT_EQ(entries[1].categories,
            (std::vector<std::string>{"rigid", "occlusion", "wobbly"}));
  const auto warnings = capture.Warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("m.json"), std::string::npos);
  EXPECT_NE(warnings[0].find("wobbly"), std::string::npos);
  EXPECT_TRUE(entries[2].categories.empty());
}

TEST(DatasetTest, RejectsBadJsonManifests) {
  test::TempDir dir;
  test::WriteFile(dir / "broken.json", "{\"sequences\": [");
  ExpectDataError([&] { ReadManifest(dir / "broken.json"); }, "broken.json");
  test::WriteFile(dir / "shape.json", R"({"seqs": []})");
  ExpectDataError([&] { ReadManifest(dir / "shape.json"); }, "shape.json");
  test::WriteFile(dir / "twice.json",
                  R"({"sequences": [{"name": "a"}, {"name": "b"}, {"name": "a"}]})");
  ExpectDataError([&] { ReadManifest(dir / "twice.json"); }, "twice.json");
  test::WriteFile(dir / "words.json",
                  R"({"sequences": [{"name": "a", "categories": "human"}]})");
  ExpectDataError([&] { ReadManifest(dir / "words.json"); }, "words.json");
}

// A manifest or list of more sequences than a dataset may have is refused
// at the first line past the limit (a 200 MB manifest took 2.3 GB).
TEST(DatasetTest, ManifestsOfMoreSequencesThanTheLimitAreRefused) {
  test::TempDir dir;
  std::string csv = "name,categories\n", list, json = "{\"sequences\": [";
  for (int i = 0; i <= 100000; ++i) {
    const std::string name = "s" + std::to_string(i);
    csv += name + ",human\n";
    list += name + "\n";
    json += std::string(i ? "," : "") + "{\"name\": \"" + name + "\"}";
  }
  test::WriteFile(dir / "manifest.csv", csv);
  ExpectDataError([&] { ReadManifest(dir / "manifest.csv"); }, "manifest.csv", 100002);
  test::WriteFile(dir / "manifest.json", json + "]}");
  ExpectDataError([&] { ReadManifest(dir / "manifest.json"); }, "manifest.json");
  std::filesystem::remove(dir / "manifest.csv");
  std::filesystem::remove(dir / "manifest.json");
  test::WriteFile(dir / "list.txt", list);
  ExpectDataError([&] { ReadDataset(dir.path()); }, "list.txt", 100001);
  // At the limit the manifest is read.
  csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
  test::WriteFile(dir / "manifest.csv", csv);
  EXPECT_EQ(ReadManifest(dir / "manifest.csv").size(), 100000u);
}

// A FIFO manifest was passed over (the folders listed instead of the
// manifest's sequences); now it is refused by name.
TEST(DatasetTest, AManifestThatIsNotAFileIsRefusedByName) {
  test::TempDir dir;
  MakePtbSequence(dir / "a", {Box{1, 2, 3, 4}});
  ASSERT_EQ(::mkfifo((dir / "manifest.json").c_str(), 0600), 0);
  ExpectDataError([&] { ReadDataset(dir.path()); }, "manifest.json");
}

// A manifest that is a symlink out of the dataset folder was read (one
// naming /etc/passwd's lines as sequences); a sequence folder that is a
// symlink out is followed when asked (follow_links), as the tune and test
// splits' subsets are made.
TEST(DatasetTest, AManifestLinkedFromOutsideIsRefused) {
  test::TempDir outside;
  test::WriteFile(outside / "manifest.json", R"({"sequences": [{"name": "a"}]})");
  test::TempDir dir;
  MakePtbSequence(outside / "a", {Box{1, 2, 3, 4}});
  fs::create_directory_symlink(outside / "a", dir / "a");
  DatasetOptions follow;
  follow.follow_links = true;
  EXPECT_EQ(ReadDataset(dir.path(), follow).sequences.size(), 1u);  // the folder, linked
  fs::create_symlink(outside / "manifest.json", dir / "manifest.json");
  ExpectDataError([&] { ReadDataset(dir.path()); }, "manifest.json");
  fs::remove(dir / "manifest.json");
  test::WriteFile(dir / "real.json", R"({"sequences": [{"name": "a"}]})");
  fs::create_symlink("real.json", dir / "manifest.json");  // inside: fine
  EXPECT_EQ(ReadDataset(dir.path(), follow).sequences.size(), 1u);
}

// Expects ReadDataset(dir, options) to refuse the sequence folder dir/name,
// a symlink to `target` outside dir, naming the link, its target, the
// dataset folder and the flag that allows it.
void ExpectLinkRefused(const fs::path& dir,
                       const std::string& name,
                       const fs::path& target,
                       const DatasetOptions& options = {}) {
  try {
    ReadDataset(dir, options);
    ADD_FAILURE() << "no DataError for " << name;
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), (dir / name).string()) << what;
    EXPECT_NE(what.find("a symlink to " + fs::weakly_canonical(target).string()),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("outside the dataset folder " + dir.string()), std::string::npos)
        << what;
    EXPECT_NE(what.find("--follow-links"), std::string::npos) << what;
  }
}

// Issue 15: a downloaded dataset's sequence folder that is a symlink to a
// folder elsewhere (/home/..., /etc) was followed silently. It is refused,
// whichever list names it, and the whole read fails as for a missing
// sequence; follow_links reads it.
TEST(DatasetTest, ASequenceFolderLinkedFromOutsideIsRefusedUnlessLinksAreFollowed) {
  test::TempDir outside;
  MakePtbSequence(outside / "b", {Box{1, 2, 3, 4}, Box{2, 2, 3, 4}});
  test::TempDir dir;
  MakePtbSequence(dir / "a", {Box{1, 2, 3, 4}});
  fs::create_directory_symlink(outside / "b", dir / "b");
  DatasetOptions follow;
  follow.follow_links = true;

  // Found by listing the folder.
  ExpectLinkRefused(dir.path(), "b", outside / "b");
  Dataset read = ReadDataset(dir.path(), follow);
  ASSERT_EQ(read.sequences.size(), 2u);
  EXPECT_EQ(read.sequences[1].name, "b");
  EXPECT_EQ(read.sequences[1].dir, dir / "b");
  EXPECT_EQ(ReadGroundTruth(read.sequences[1].dir).size(), 2u);

  // Named by list.txt.
  test::WriteFile(dir / "list.txt", "a\nb\n");
  ExpectLinkRefused(dir.path(), "b", outside / "b");
  EXPECT_EQ(ReadDataset(dir.path(), follow).sequences.size(), 2u);

  // Named by a manifest, even one that lists only the linked sequence; the
  // other options do not change it.
  WriteManifest(dir / "manifest.json", {{"b", {"rigid"}}});
  DatasetOptions derive;
  derive.derive_speed = true;
  ExpectLinkRefused(dir.path(), "b", outside / "b", derive);
  derive.follow_links = true;
  read = ReadDataset(dir.path(), derive);
  ASSERT_EQ(read.sequences.size(), 1u);
  EXPECT_TRUE(read.sequences[0].speed.has_value());

  // A link through a link inside that ends outside is outside.
  fs::remove(dir / "manifest.json");
  fs::remove(dir / "list.txt");
  fs::remove(dir / "b");
  fs::create_directory_symlink(outside.path(), dir / ".out");  // hidden: not listed
  fs::create_directory_symlink(dir / ".out" / "b", dir / "b");
  ExpectLinkRefused(dir.path(), "b", outside / "b");
}

// A link whose target is inside the dataset folder (a split that renames or
// aliases its own sequences) needs no flag, relative or absolute; nor does a
// dataset folder that is itself reached through a symlink.
TEST(DatasetTest, ASequenceFolderLinkedFromInsideIsRead) {
  test::TempDir root;
  const fs::path dir = root / "dataset";
  // (A PTB ground truth is named after the folder's name, the link's.)
  MakePtbSequence(dir / "store" / "a", {Box{1, 2, 3, 4}});
  MakePtbSequence(dir / "store" / "b", {Box{1, 2, 3, 4}});
  fs::create_directory_symlink("store/a", dir / "a");
  fs::create_directory_symlink(dir / "store" / "b", dir / "b");
  WriteManifest(dir / "manifest.json", {{"a", {}}, {"b", {}}});
  Dataset read = ReadDataset(dir);
  ASSERT_EQ(read.sequences.size(), 2u);
  EXPECT_EQ(read.sequences[0].dir, dir / "a");
  fs::create_directory_symlink(dir, root / "alias");
  read = ReadDataset(root / "alias");
  ASSERT_EQ(read.sequences.size(), 2u);
  EXPECT_EQ(ReadGroundTruth(read.sequences[1].dir).size(), 1u);
}

// ReadDataset reads a sequence's attributes.json and (derive_speed) its
// ground truth itself, not through ReadSequenceInfo's checks: a symlink
// from either out of the sequence folder was read (and its first bytes
// quoted in the error). Both are refused, links followed or not.
TEST(DatasetTest, AMetadataFileLinkedFromOutsideItsSequenceIsRefused) {
  test::TempDir outside;
  test::WriteFile(outside / "secret.json", "{ secret");
  WritePtbGroundTruth(outside / "truth.txt", {Box{1, 2, 3, 4}, Box{2, 2, 3, 4}});
  test::TempDir dir;
  MakePtbSequence(dir / "a", {Box{1, 2, 3, 4}});
  fs::create_symlink(outside / "secret.json", dir / "a" / "attributes.json");
  for (const bool follow_links : {false, true}) {
    DatasetOptions options;
    options.follow_links = follow_links;
    ExpectDataError([&] { ReadDataset(dir.path(), options); }, "a/attributes.json");
  }
  fs::remove(dir / "a" / "attributes.json");
  fs::remove(dir / "a" / "a.txt");
  fs::create_symlink(outside / "truth.txt", dir / "a" / "a.txt");
  ExpectDataError([&] { ReadGroundTruth(dir / "a"); }, "a/a.txt");
  DatasetOptions derive;
  derive.derive_speed = true;
  ExpectDataError([&] { ReadDataset(dir.path(), derive); }, "a/a.txt");
  // Inside the sequence, a link is read.
  fs::remove(dir / "a" / "a.txt");
  WritePtbGroundTruth(dir / "a" / "truth.txt", {Box{1, 2, 3, 4}, Box{2, 2, 3, 4}});
  fs::create_symlink("truth.txt", dir / "a" / "a.txt");
  EXPECT_EQ(ReadGroundTruth(dir / "a").size(), 2u);
}

// The refusal comes before anything inside the linked folder is opened: its
// attributes.json and ground truth are decoys that fail differently when
// read (as they are with follow_links).
TEST(DatasetTest, ALinkedSequenceIsRefusedBeforeItsFilesAreOpened) {
  test::TempDir outside;
  fs::create_directories(outside / "b");
  test::WriteFile(outside / "b" / "b.txt", "not a ground truth\n");
  test::WriteFile(outside / "b" / "attributes.json", "{ not json");
  test::TempDir dir;
  MakePtbSequence(dir / "a", {Box{1, 2, 3, 4}, Box{1, 2, 3, 4}});
  fs::create_directory_symlink(outside / "b", dir / "b");
  DatasetOptions options;
  options.derive_speed = true;
  ExpectLinkRefused(dir.path(), "b", outside / "b", options);
  // Followed, the decoys are read and refused by name.
  options.follow_links = true;
  ExpectDataError([&] { ReadDataset(dir.path(), options); }, "attributes.json");
  // With a manifest attributes.json is not read, the ground truth is.
  WriteManifest(dir / "manifest.json", {{"a", {}}, {"b", {}}});
  options.follow_links = false;
  ExpectLinkRefused(dir.path(), "b", outside / "b", options);
  options.follow_links = true;
  ExpectDataError([&] { ReadDataset(dir.path(), options); }, "b.txt");
}

// Words outside the table are named for the first five; a binary manifest
// named thousands, each in full (a 1 MB word filled the terminal).
TEST(DatasetTest, UnknownCategoriesAreNamedFiveTimesAtMost) {
  test::TempDir dir;
  std::string csv = "name,categories\n";
  for (int i = 0; i < 50; ++i) csv += "s" + std::to_string(i) + ",word" + std::to_string(i) + "\n";
  csv += "long," + std::string(100000, 'x') + "\n";
  test::WriteFile(dir / "manifest.csv", csv);
  WarningCapture capture;
  EXPECT_EQ(ReadManifest(dir / "manifest.csv").size(), 51u);
  const auto warnings = capture.Warnings();
  ASSERT_EQ(warnings.size(), 6u);
  EXPECT_NE(warnings[0].find("\"word0\" is not a category"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[5].find("more words that are not categories"), std::string::npos);
}

TEST(DatasetTest, ReadsACsvManifest) {
  test::TempDir dir;
  test::WriteFile(dir / "manifest.csv",
                  "name,categories\n"
                  "# the validation set\n"
                  "bear_front,animal,large,slow,occlusion,active\n"
                  "\n"
                  "new_ex_occ4, human small fast ,occlusion;passive\n"
                  "child\n");
  const std::vector<ManifestEntry> entries = ReadManifest(dir / "manifest.csv");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].categories,
            (std::vector<std::string>{"animal", "large", "slow", "occlusion", "active"}));
  EXPECT_EQ(entries[1].name, "new_ex_occ4");
  EXPECT_EQ(entries[1].categories,
            (std::vector<std::string>{"human", "small", "fast", "occlusion", "passive"}));
  EXPECT_EQ(entries[2].name, "child");
  EXPECT_TRUE(entries[2].categories.empty());

  test::WriteFile(dir / "bad.csv", "a,human\n,animal\n");
  ExpectDataError([&] { ReadManifest(dir / "bad.csv"); }, "bad.csv", 2);
}

TEST(DatasetTest, WriteManifestRoundTripsInBothFormats) {
  test::TempDir dir;
  const std::vector<ManifestEntry> entries = {
      {"a", {"human", "small", "fast", "occlusion", "active"}},
      {"b", {}},
      {"c", {"rigid"}}};
  WriteManifest(dir / "manifest.json", entries);
  EXPECT_EQ(ReadManifest(dir / "manifest.json"), entries);
  EXPECT_NE(test::ReadFile(dir / "manifest.json").find("\"sequences\""),
            std::string::npos);
  WriteManifest(dir / "manifest.csv", entries);
  EXPECT_EQ(ReadManifest(dir / "manifest.csv"), entries);
  EXPECT_THROW(WriteManifest(dir / "x.json", {{"a", {}}, {"a", {}}}), DataError);
}

TEST(DatasetTest, ReadsADatasetFromItsManifest) {
  test::TempDir dir;
  MakePtbSequence(dir / "s1", {Box{0, 0, 10, 10}});
  MakePtbSequence(dir / "s2", {Box{0, 0, 10, 10}});
  WriteManifest(dir / "manifest.json", {{"s2", {"human"}}, {"s1", {"rigid", "fast"}}});
  const Dataset dataset = ReadDataset(dir.path());
  EXPECT_EQ(dataset.manifest, dir / "manifest.json");
  ASSERT_EQ(dataset.sequences.size(), 2u);
  // Manifest order, not folder order.
  EXPECT_EQ(dataset.sequences[0].name, "s2");
  EXPECT_EQ(dataset.sequences[0].dir, dir / "s2");
  EXPECT_TRUE(dataset.sequences[1].HasCategory("fast"));
  EXPECT_FALSE(dataset.sequences[1].speed.has_value());

  // A listed sequence without a folder: the manifest is named.
  WriteManifest(dir / "manifest.json", {{"s1", {}}, {"gone", {}}});
  ExpectDataError([&] { ReadDataset(dir.path()); }, "manifest.json");
  ExpectDataError([&] { ReadDataset(dir / "nothing"); }, "nothing");
}

// The name becomes the sequence folder read and the results file written
// (track --dataset wrote outside --out, eval read from there).
TEST(DatasetTest, SequenceNamesThatArePathsAreRefused) {
  test::TempDir outside;
  MakePtbSequence(outside / "decoy", {Box{0, 0, 10, 10}});
  test::TempDir dir;
  MakePtbSequence(dir / "s1", {Box{0, 0, 10, 10}});
  const std::string up = "../" + outside.path().filename().string() + "/decoy";
  const std::string absolute = (outside / "decoy").string();
  for (const std::string& name : {up, absolute, std::string("s1/."), std::string("..")}) {
    test::WriteFile(dir / "manifest.json",
                    R"({"sequences": [{"name": "s1"}, {"name": ")" + name + "\"}]}");
    ExpectDataError([&] { ReadDataset(dir.path()); }, "manifest.json");
    test::WriteFile(dir / "m.csv", "name\ns1\n" + name + ",human\n");
    ExpectDataError([&] { ReadManifest(dir / "m.csv"); }, "m.csv");
  }
  fs::remove(dir / "manifest.json");
  test::WriteFile(dir / "list.txt", "s1\n" + up + "\n");
  ExpectDataError([&] { ReadDataset(dir.path()); }, "list.txt");
}

TEST(DatasetTest, WithoutAManifestListsTheSequenceFolders) {
  test::TempDir dir;
  MakePtbSequence(dir / "zeta", {Box{0, 0, 10, 10}});
  MakePtbSequence(dir / "alpha", {Box{0, 0, 10, 10}});
  fs::create_directories(dir / "vot_seq");
  WriteVotGroundTruth(dir / "vot_seq" / "groundtruth.txt", {Box{1, 2, 3, 4}});
  fs::create_directories(dir / "not_a_sequence");
  fs::create_directories(dir / ".hidden");
  test::WriteFile(dir / "alpha" / "attributes.json",
                  R"({"categories": ["human", "slow"]})");
  const Dataset dataset = ReadDataset(dir.path());
  EXPECT_TRUE(dataset.manifest.empty());
  ASSERT_EQ(dataset.sequences.size(), 3u);
  EXPECT_EQ(dataset.sequences[0].name, "alpha");
  EXPECT_EQ(dataset.sequences[0].categories, (std::vector<std::string>{"human", "slow"}));
  EXPECT_EQ(dataset.sequences[1].name, "vot_seq");
  EXPECT_EQ(dataset.sequences[2].name, "zeta");

  // VOT's list.txt names the sequences when there is no manifest.
  test::WriteFile(dir / "list.txt", "zeta\nvot_seq\n");
  const Dataset listed = ReadDataset(dir.path());
  ASSERT_EQ(listed.sequences.size(), 2u);
  EXPECT_EQ(listed.sequences[0].name, "zeta");

  test::TempDir empty;
  ExpectDataError([&] { ReadDataset(empty.path()); }, empty.path().filename().string());
}

TEST(DatasetTest, GroundTruthComesFromPtbOrVotFiles) {
  test::TempDir dir;
  MakePtbSequence(dir / "p", {Box{1, 2, 3, 4}, std::nullopt});
  EXPECT_EQ(GroundTruthFile(dir / "p"), dir / "p" / "p.txt");
  const std::vector<MaybeBox> ptb = ReadGroundTruth(dir / "p");
  ASSERT_EQ(ptb.size(), 2u);
  EXPECT_EQ(ptb[0], (MaybeBox{Box{1, 2, 3, 4}}));
  EXPECT_FALSE(ptb[1].has_value());

  fs::create_directories(dir / "v");
  test::WriteFile(dir / "v" / "groundtruth.txt", "5,6,7,8\nnan,nan,nan,nan\n");
  EXPECT_EQ(ReadGroundTruth(dir / "v").size(), 2u);

  fs::create_directories(dir / "none");
  ExpectDataError([&] { ReadGroundTruth(dir / "none"); }, "none");
  // A malformed line is named by file and line.
  test::WriteFile(dir / "p" / "p.txt", "1,2,3,4,1\n1,2,x,4,2\n");
  ExpectDataError([&] { ReadGroundTruth(dir / "p"); }, "p.txt", 2);
}

TEST(DatasetTest, TargetSpeedIsTheLargestChangeBetweenVisibleFrames) {
  // (0,0,10,10) -> (5,0,10,10): IoU 50/150, speed 2/3; the pair around the
  // gap is skipped even though its boxes are far apart.
  const std::vector<MaybeBox> truth = {Box{0, 0, 10, 10},
                                       Box{0, 0, 10, 10},
                                       Box{5, 0, 10, 10},
                                       std::nullopt,
                                       Box{300, 300, 10, 10}};
  EXPECT_DOUBLE_EQ(*TargetSpeed(truth), 2.0 / 3.0);
  EXPECT_EQ(*TargetSpeed({Box{0, 0, 10, 10}, Box{0, 0, 10, 10}}), 0.0);
  EXPECT_FALSE(
      TargetSpeed({Box{0, 0, 10, 10}, std::nullopt, Box{0, 0, 10, 10}}).has_value());
  EXPECT_FALSE(TargetSpeed({}).has_value());
}

TEST(DatasetTest, TargetSpeedOfThePtbValidationSequences) {
  RGBD_REQUIRE_SHARED_DATA(data);
  // bear_front: the fastest change is frames 123 -> 124, (214,212,93,76) ->
  // (205,225,105,36): intersection 93 x 36 = 3348, union 7068 + 3780 - 3348
  // = 7500, speed 1 - 3348/7500 = 0.5536.
  EXPECT_DOUBLE_EQ(*TargetSpeed(ReadGroundTruth(data / "ptb" / "bear_front")),
                   1.0 - 3348.0 / 7500.0);
  // new_ex_occ4: frames 27 -> 28, (384,238,43,236) -> (386,309,36,149):
  // intersection 36 x 149 = 5364, union 10148 + 5364 - 5364 = 10148.
  EXPECT_DOUBLE_EQ(*TargetSpeed(ReadGroundTruth(data / "ptb" / "new_ex_occ4")),
                   1.0 - 5364.0 / 10148.0);
}

TEST(DatasetTest, DeriveSpeedReplacesTheManifestsSlowAndFast) {
  test::TempDir dir;
  MakePtbSequence(dir / "still", {Box{0, 0, 10, 10}, Box{0, 0, 10, 10}});
  MakePtbSequence(dir / "moving", {Box{0, 0, 10, 10}, Box{5, 0, 10, 10}});
  MakePtbSequence(dir / "blinking", {Box{0, 0, 10, 10}, std::nullopt});
  WriteManifest(dir / "manifest.json",
                {{"still", {"human", "fast"}},
                 {"moving", {"slow", "occlusion"}},
                 {"blinking", {"fast"}}});
  DatasetOptions options;
  options.derive_speed = true;
  WarningCapture capture;
  const Dataset dataset = ReadDataset(dir.path(), options);
  EXPECT_EQ(dataset.sequences[0].categories, (std::vector<std::string>{"human", "slow"}));
  EXPECT_EQ(*dataset.sequences[0].speed, 0.0);
  EXPECT_EQ(dataset.sequences[1].categories,
            (std::vector<std::string>{"occlusion", "fast"}));
  EXPECT_DOUBLE_EQ(*dataset.sequences[1].speed, 2.0 / 3.0);
  // Unknown speed: neither, with a warning naming the ground truth.
  EXPECT_TRUE(dataset.sequences[2].categories.empty());
  ASSERT_EQ(capture.Warnings().size(), 1u);
  EXPECT_NE(capture.Warnings()[0].find("blinking.txt"), std::string::npos);

  // The threshold decides: 2/3 is not above 0.7.
  options.fast_speed = 0.7;
  EXPECT_TRUE(ReadDataset(dir.path(), options).sequences[1].HasCategory("slow"));
  options.fast_speed = 1.0;
  EXPECT_FALSE(options.Check());
  EXPECT_THROW(ReadDataset(dir.path(), options), std::invalid_argument);
}

TEST(DatasetTest, ResultsCarryConfidenceInAColumnOrAConfFile) {
  test::TempDir dir;
  fs::create_directories(dir / "res" / "kcf");
  fs::create_directories(dir / "res" / "rgbd");
  fs::create_directories(dir / "res" / ".git");
  EXPECT_EQ(ListTrackers(dir / "res"), (std::vector<std::string>{"kcf", "rgbd"}));
  ExpectDataError([&] { ListTrackers(dir / "nores"); }, "nores");
  EXPECT_EQ(ResultsFile(dir / "res", "kcf", "bear"), dir / "res" / "kcf" / "bear.txt");
  // `eval --trackers ../x` or a sequence "/etc/passwd" stays inside the folder.
  const auto refusal = [&](const std::string& tracker, const std::string& sequence) {
    try {
      ResultsFile(dir / "res", tracker, sequence);
    } catch (const DataError& e) {
      EXPECT_EQ(e.file(), (dir / "res").string());
      return std::string(e.what());
    }
    return std::string("no DataError");
  };
  EXPECT_NE(refusal("../kcf", "bear").find("\"../kcf\" is not a plain tracker name"),
            std::string::npos);
  EXPECT_NE(refusal("kcf", "/etc/passwd").find("\"/etc/passwd\" is not a plain sequence"),
            std::string::npos);
  EXPECT_NE(refusal("..", "bear").find("not a plain tracker"), std::string::npos);

  const fs::path file = dir / "res" / "kcf" / "bear.txt";
  test::WriteFile(file, "10,20,40,60,0,0.75\nNaN,NaN,NaN,NaN,1,0.1\n1,2,3,4\n");
  std::vector<TrackResult> results = ReadTrackerResults(file);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].box, (MaybeBox{Box{10, 20, 30, 40}}));
  EXPECT_EQ(results[0].confidence, 0.75);
  EXPECT_FALSE(results[1].box.has_value());
  EXPECT_EQ(results[2].confidence, 1.0);

  // A sibling .conf wins over the column.
  test::WriteFile(dir / "res" / "kcf" / "bear.conf", "0.5\n0.25\n0.125\n");
  results = ReadTrackerResults(file);
  EXPECT_EQ(results[0].confidence, 0.5);
  EXPECT_EQ(results[2].confidence, 0.125);
  // One value a frame, or the file is named.
  test::WriteFile(dir / "res" / "kcf" / "bear.conf", "0.5\n0.25\n");
  ExpectDataError([&] { ReadTrackerResults(file); }, "bear.conf");
  test::WriteFile(dir / "res" / "kcf" / "bear.conf", "0.5\nhigh\n0.1\n");
  ExpectDataError([&] { ReadTrackerResults(file); }, "bear.conf", 2);
  // A malformed results line: file and line.
  fs::remove(dir / "res" / "kcf" / "bear.conf");
  test::WriteFile(file, "10,20,40,60\n10,20,40\n");
  ExpectDataError([&] { ReadTrackerResults(file); }, "bear.txt", 2);
}

TEST(DatasetTest, AFolderListedWithoutAManifestIsBoundedInEntries) {
  test::TempDir dir;
  for (const char* name : {"b", "a", ".hidden", "c"}) fs::create_directories(dir / name);
  test::WriteFile(dir / "notes.txt", "x");
  const auto all = [](const fs::path&) { return true; };
  EXPECT_EQ(ListSubfolders(dir.path(), all), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(ListSubfolders(dir.path(), [](const fs::path& p) { return p.filename() != "b"; }),
            (std::vector<std::string>{"a", "c"}));
  // Five entries of every kind (the hidden folder and the file count: they
  // cost the listing as much): four are refused, naming the folder.
  EXPECT_EQ(ListSubfolders(dir.path(), all, 5).size(), 3u);
  try {
    ListSubfolders(dir.path(), all, 4);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), dir.path().string());
    EXPECT_NE(std::string(e.what()).find("more than 4 entries"), std::string::npos) << e.what();
  }
}

TEST(DatasetTest, TableCategoriesInThePapersOrder) {
  EXPECT_EQ(TableCategories().size(), 11u);
  EXPECT_EQ(TableCategories()[0], "human");
  EXPECT_EQ(TableCategories()[8], "no_occlusion");
}

}  // namespace
}  // namespace rgbd::tracking
