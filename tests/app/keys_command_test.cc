// rgbdtrack keys through the real binary: the key map's table without a
// display, docs/guide.md's copy of it up to date, and --update rewriting
// only what lies between the markers.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"

namespace rgbd::test {
namespace {

constexpr char kBegin[] = "<!-- keys:begin -->\n";
constexpr char kEnd[] = "<!-- keys:end -->";
// Nothing to show it on: the command must not need one.
constexpr char kNoDisplay[] = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";

// The text between the markers; empty when they are missing.
std::string TableIn(const std::string& text) {
  const std::size_t begin = text.find(kBegin);
  const std::size_t end = text.find(kEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return {};
  return text.substr(begin + std::string(kBegin).size(),
                     end - begin - std::string(kBegin).size());
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(KeysCommandTest, PrintsEveryKeyOfTheWindowAsAMarkdownTableWithoutADisplay) {
  const CommandRun run = RunRgbdtrack("keys --markdown", kNoDisplay);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(run.out.rfind("| Action | Default key | What it does |\n|---|---|---|\n", 0),
            0u)
      << run.out;
  // Rows a user would look for, with the keys of main_window.cc.
  EXPECT_NE(run.out.find("| Navigate \u25B8 Next Unreviewed Frame | `U` | "),
            std::string::npos);
  EXPECT_NE(run.out.find("| Navigate \u25B8 Forward 10 Frames | `V`, `Shift+F` | "),
            std::string::npos);
  EXPECT_NE(run.out.find("| Edit \u25B8 Redo | `Ctrl+Shift+Z` | "), std::string::npos);
  EXPECT_NE(run.out.find("| Help \u25B8 Keyboard Shortcuts | `F1` | "),
            std::string::npos);
  // One row per action (ui_key_map_test: at least 40), none undescribed.
  int rows = 0;
  for (std::size_t at = run.out.find("\n| "); at != std::string::npos;
       at = run.out.find("\n| ", at + 1)) {
    ++rows;
  }
  EXPECT_GE(rows - 1, 40);  // less the header
  EXPECT_EQ(run.out.find("|  |"), std::string::npos) << run.out;
  // Plain: one line an action, with the settings key that remaps it.
  const CommandRun plain = RunRgbdtrack("keys", kNoDisplay);
  ASSERT_EQ(plain.status, 0) << plain.output;
  EXPECT_NE(plain.out.find("keys/navigate.next_unreviewed_frame\n"), std::string::npos)
      << plain.out;
}

TEST(KeysCommandTest, TheGuidesKeyTableIsTheKeyMaps) {
  const CommandRun run = RunRgbdtrack("keys --markdown", kNoDisplay);
  ASSERT_EQ(run.status, 0) << run.output;
  const std::string guide = ReadFile(std::string(RGBD_SOURCE_DIR) + "/docs/guide.md");
  ASSERT_NE(guide.find(kBegin), std::string::npos)
      << "docs/guide.md lost its key markers";
  const std::string table = TableIn(guide);
  if (table == run.out) return;
  // Only the rows that differ: the whole table would bury them.
  const std::vector<std::string> documented = Lines(table);
  const std::vector<std::string> registered = Lines(run.out);
  std::string diff;
  for (const std::string& line : documented) {
    if (std::find(registered.begin(), registered.end(), line) == registered.end()) {
      diff += "  only in docs/guide.md: " + line + "\n";
    }
  }
  for (const std::string& line : registered) {
    if (std::find(documented.begin(), documented.end(), line) == documented.end()) {
      diff += "  only in the key map:   " + line + "\n";
    }
  }
  if (diff.empty()) diff = "  the same rows in another order\n";
  ADD_FAILURE() << "docs/guide.md's key table differs from the key map (a key was added, "
                   "renamed or changed):\n"
                << diff << "Regenerate it with:\n  " << RGBDTRACK_BINARY
                << " keys --update " << RGBD_SOURCE_DIR << "/docs/guide.md";
}

TEST(KeysCommandTest, UpdateRewritesOnlyTheTableBetweenTheMarkers) {
  TempDir dir;
  const std::string file = (dir / "guide.md").string();
  WriteFile(file,
            std::string("# Guide\n\nBefore.\n") + kBegin + "| stale |\n" + kEnd +
                "\n\nAfter.\n");
  const CommandRun run = RunRgbdtrack("keys --update " + file, kNoDisplay);
  ASSERT_EQ(run.status, 0) << run.output;
  const CommandRun table = RunRgbdtrack("keys --markdown", kNoDisplay);
  EXPECT_EQ(
      ReadFile(file),
      std::string("# Guide\n\nBefore.\n") + kBegin + table.out + kEnd + "\n\nAfter.\n");
  // Without markers the file stays as it was, and the message says what is missing.
  WriteFile(file, "# Guide\n");
  const CommandRun bad = RunRgbdtrack("keys --update " + file, kNoDisplay);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("<!-- keys:begin -->"), std::string::npos) << bad.err;
  EXPECT_EQ(ReadFile(file), "# Guide\n");
}

}  // namespace
}  // namespace rgbd::test
