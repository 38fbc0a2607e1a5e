#include "tracking/core/text_io.h"

#include <cmath>
#include <limits>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::ReadFile;
using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;

// Runs `fn`, which must throw DataError, and returns its message.
template <typename Fn>
std::string DataErrorOf(Fn fn) {
  try {
    fn();
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no DataError";
  return "";
}

TEST(TextIoTest, ReadLinesStripsTerminatorsAndByteOrderMark) {
  TempDir dir;
  WriteFile(dir / "a.txt", "\xEF\xBB\xBFone\r\ntwo\n\nthree");
  const std::vector<std::string> lines = ReadLines(dir / "a.txt");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "one");
  EXPECT_EQ(lines[1], "two");
  EXPECT_EQ(lines[2], "");
  EXPECT_EQ(lines[3], "three");
  // A final newline does not add an empty line.
  WriteFile(dir / "b.txt", "x\n");
  EXPECT_EQ(ReadLines(dir / "b.txt").size(), 1u);
  WriteFile(dir / "c.txt", "");
  EXPECT_TRUE(ReadLines(dir / "c.txt").empty());
}

TEST(TextIoTest, ReadLinesOfMissingFileNamesIt) {
  TempDir dir;
  const std::string message = DataErrorOf([&] { ReadLines(dir / "absent.txt"); });
  EXPECT_NE(message.find("absent.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  std::filesystem::create_directories(dir / "folder.txt");
  const std::string folder = DataErrorOf([&] { ReadLines(dir / "folder.txt"); });
  EXPECT_NE(folder.find("folder.txt: is a folder"), std::string::npos) << folder;
}

// A FIFO given as a list or ground truth blocked the open for ever.
TEST(TextIoTest, ReadLinesRefusesWhatIsNotARegularFile) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "gt.txt").c_str(), 0600), 0);
  const std::string message = DataErrorOf([&] { ReadLines(dir / "gt.txt"); });
  EXPECT_NE(message.find("gt.txt: is a FIFO (named pipe), not a regular file"), std::string::npos)
      << message;
}

// A file bigger than any list or ground truth (here sparse: no disk used) is
// refused from its size, before a byte is read.
TEST(TextIoTest, ReadLinesRefusesAFileOverTheSizeLimit) {
  TempDir dir;
  WriteFile(dir / "huge.txt", "1,2,3,4\n");
  std::filesystem::resize_file(dir / "huge.txt", kMaxTextFileBytes + 1);
  const std::string message = DataErrorOf([&] { ReadLines(dir / "huge.txt"); });
  EXPECT_NE(message.find("huge.txt: 64 MB, more than the 64 MB"), std::string::npos)
      << message;
  std::filesystem::resize_file(dir / "huge.txt", 100);
  EXPECT_EQ(ReadLines(dir / "huge.txt").size(), 2u);  // "1,2,3,4" and the NUL bytes
}

// A million newlines are 1 MB on disk but would take 32 MB as lines; one
// more than the limit is refused, the limit itself is read.
TEST(TextIoTest, ReadLinesRefusesMoreLinesThanTheLimit) {
  TempDir dir;
  WriteFile(dir / "at_limit.txt", std::string(kMaxTextLines, '\n'));
  EXPECT_EQ(ReadLines(dir / "at_limit.txt").size(), kMaxTextLines);
  WriteFile(dir / "over.txt", std::string(kMaxTextLines, '\n') + "x");
  const std::string message = DataErrorOf([&] { ReadLines(dir / "over.txt"); });
  EXPECT_NE(message.find("over.txt: more than 1000000 lines"), std::string::npos) << message;
}

TEST(TextIoTest, ReadTextFileKeepsTheBytesAsTheyAre) {
  TempDir dir;
  const std::string bytes("\xEF\xBB\xBF" "a\r\n\0b", 8);
  WriteFile(dir / "a.bin", bytes);
  EXPECT_EQ(ReadTextFile(dir / "a.bin"), bytes);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_NE(DataErrorOf([&] { ReadTextFile(dir / "fifo"); }).find("is a FIFO"),
            std::string::npos);
}

// What is at a path that cannot be read as a file is said as it is (a FIFO
// was "file not found", a symlink loop "outside the folder").
TEST(TextIoTest, NotAFileProblemSaysWhatIsThere) {
  TempDir dir;
  WriteFile(dir / "file", "x");
  std::filesystem::create_directory(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  std::filesystem::create_symlink(dir / "loop", dir / "loop");
  std::filesystem::create_symlink(dir / "nothing", dir / "dangling");
  std::filesystem::create_symlink("/dev/zero", dir / "zero");
  std::filesystem::create_symlink(dir / "file", dir / "link");
  EXPECT_EQ(NotAFileProblem(dir / "file"), "");
  EXPECT_EQ(NotAFileProblem(dir / "link"), "");
  EXPECT_EQ(NotAFileProblem(dir / "missing"), "");
  EXPECT_EQ(NotAFileProblem(dir / "folder"), "is a folder, not a file");
  EXPECT_EQ(NotAFileProblem(dir / "fifo"), "is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(NotAFileProblem(dir / "zero"), "is a device, not a regular file");
  EXPECT_EQ(NotAFileProblem(dir / "dangling"), "is a symlink to nothing (dangling)");
  EXPECT_NE(NotAFileProblem(dir / "loop").find("is a symlink loop"), std::string::npos);
  EXPECT_NO_THROW(RequireFileIfPresent(dir / "missing"));
  EXPECT_NE(DataErrorOf([&] { RequireFileIfPresent(dir / "fifo"); })
                .find("fifo: is a FIFO (named pipe), not a regular file; refused"),
            std::string::npos);
}

TEST(TextIoTest, ExcerptCutsLongTextAtACharacter) {
  EXPECT_EQ(Excerpt("short"), "short");
  EXPECT_EQ(Excerpt(std::string(1 << 20, 'x')), std::string(80, 'x') + "...");
  // "é" is two bytes; the cut does not split it.
  EXPECT_EQ(Excerpt("ab\xC3\xA9", 3), "ab...");
}

TEST(TextIoTest, PathsFromASequenceStayInsideIt) {
  TempDir outside;
  WriteFile(outside / "decoy.png", "x");
  TempDir dir;
  std::filesystem::create_directories(dir / "seq" / "rgb");
  const auto seq = dir / "seq";
  EXPECT_EQ(ResolveInFolder(seq, "rgb/1.png", seq / "rgb.txt", 2), seq / "rgb/1.png");
  EXPECT_EQ(ResolveInFolder(seq, "rgb/../2.png", seq / "rgb.txt", 2), seq / "rgb/../2.png");
  for (const std::string& name : {(outside / "decoy.png").string(),
                                  std::string("../x.png"),
                                  std::string("rgb/../../x.png")}) {
    const std::string message =
        DataErrorOf([&] { ResolveInFolder(seq, name, seq / "rgb.txt", 7); });
    EXPECT_NE(message.find("rgb.txt:7: \"" + name + "\""), std::string::npos) << message;
  }
  std::filesystem::create_symlink(outside / "decoy.png", seq / "rgb" / "3.png");
  EXPECT_FALSE(IsInsideFolder(seq / "rgb" / "3.png", seq));
  std::filesystem::create_directory_symlink(outside.path(), seq / "out");
  EXPECT_FALSE(IsInsideFolder(seq / "out" / "decoy.png", seq));
  EXPECT_TRUE(IsInsideFolder(seq / "rgb" / "new.png", seq / "rgb" / ".." / ""));
}

// The resolver of long lists gives ResolveInFolder's answers: a plain name,
// a subfolder that is a symlink inside or outside, a file that is a symlink
// out, "..", an absolute path.
TEST(TextIoTest, FolderResolverAgreesWithResolveInFolder) {
  TempDir outside;
  WriteFile(outside / "decoy.png", "x");
  TempDir dir;
  const auto seq = dir / "seq";
  std::filesystem::create_directories(seq / "rgb");
  std::filesystem::create_directory_symlink(seq / "rgb", seq / "frames");
  std::filesystem::create_directory_symlink(outside.path(), seq / "out");
  std::filesystem::create_symlink(outside / "decoy.png", seq / "rgb" / "3.png");
  std::filesystem::create_symlink(seq / "rgb" / "1.png", seq / "rgb" / "4.png");
  WriteFile(seq / "rgb" / "1.png", "x");
  FolderResolver resolver(seq);
  int checked = 0;  // refused names
  for (int pass = 0; pass < 2; ++pass) {  // the second from the resolver's cache
    for (const std::string& name :
         {std::string("rgb/1.png"), std::string("rgb/2.png"), std::string("frames/1.png"),
          std::string("out/decoy.png"), std::string("rgb/3.png"), std::string("rgb/4.png"),
          std::string("rgb/../1.png"), std::string("../x.png"), std::string("top.png"),
          (outside / "decoy.png").string()}) {
      std::string expected, got;
      try {
        expected = ResolveInFolder(seq, name, seq / "rgb.txt", 3).string();
      } catch (const DataError& e) {
        expected = std::string("error: ") + e.what();
      }
      try {
        got = resolver.Resolve(name, seq / "rgb.txt", 3).string();
      } catch (const DataError& e) {
        got = std::string("error: ") + e.what();
      }
      EXPECT_EQ(got, expected) << name;
      checked += got.rfind("error: ", 0) == 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(checked, 2 * 4);  // out/decoy.png, rgb/3.png, ../x.png and the absolute path
}

TEST(TextIoTest, RowMessagesAreShortAndSayAtLeastForNoUpperLimit) {
  TempDir dir;
  std::string message = DataErrorOf([&] {
    ParseNumberRow("1,2,3", dir / "gt.txt", 4, 4, std::numeric_limits<std::size_t>::max());
  });
  EXPECT_NE(message.find("gt.txt:4: expected at least 4 fields, found 3"),
            std::string::npos)
      << message;
  // A 20 MB line was echoed whole.
  message = DataErrorOf(
      [&] { ParseNumberRow(std::string(20 << 20, 'x'), dir / "gt.txt", 1, 4, 4); });
  EXPECT_LT(message.size(), 200u);
  message = DataErrorOf([&] {
    ParseNumberRow("1,2,3," + std::string(1 << 20, 'y'), dir / "gt.txt", 1, 4, 4);
  });
  EXPECT_LT(message.size(), 200u);
}

TEST(TextIoTest, PlainNamesHaveNoPathInThem) {
  EXPECT_TRUE(IsPlainName("bear_front"));
  EXPECT_TRUE(IsPlainName("a..b"));
  for (const std::string& name : {std::string(""), std::string("."), std::string(".."),
                                  std::string("a/b"), std::string("/tmp"),
                                  std::string("a\\b"), std::string("a\0b", 3)}) {
    EXPECT_FALSE(IsPlainName(name)) << name;
  }
}

TEST(TextIoTest, FrameLinesDropTrailingBlanksButRefuseInnerOnes) {
  TempDir dir;
  WriteFile(dir / "gt.txt", "1,2,3,4\n5,6,7,8\n\n  \n");
  EXPECT_EQ(ReadFrameLines(dir / "gt.txt").size(), 2u);
  WriteFile(dir / "bad.txt", "1,2,3,4\n\n5,6,7,8\n");
  const std::string message = DataErrorOf([&] { ReadFrameLines(dir / "bad.txt"); });
  EXPECT_NE(message.find("bad.txt:2:"), std::string::npos) << message;
}

TEST(TextIoTest, DataLinesSkipCommentsAndBlanksAndKeepLineNumbers) {
  TempDir dir;
  WriteFile(dir / "list.txt", "# header\n\n  1 a.png  \n# more\n2 b.png\n");
  const std::vector<NumberedLine> lines = ReadDataLines(dir / "list.txt");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].number, 3);
  EXPECT_EQ(lines[0].text, "1 a.png");
  EXPECT_EQ(lines[1].number, 5);
  EXPECT_EQ(lines[1].text, "2 b.png");
}

TEST(TextIoTest, ToLowerChangesAsciiLettersOnly) {
  EXPECT_EQ(ToLower("RGBDOcc.JSON"), "rgbdocc.json");
  EXPECT_EQ(ToLower("x-1_Y \xC3\x84"), "x-1_y \xC3\x84");
}

TEST(TextIoTest, SplitFields) {
  EXPECT_EQ(SplitFields(" 1, 2 ,3 ", ','), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(SplitFields("1,,3", ','), (std::vector<std::string>{"1", "", "3"}));
  EXPECT_EQ(SplitFields("a \t b   c", ' '), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(SplitFields("   ", ',').empty());
  EXPECT_EQ(Trim("\t x y \r"), "x y");
}

TEST(TextIoTest, ParseNumberAcceptsNumbersAndNaN) {
  const std::filesystem::path file = "f.txt";
  EXPECT_DOUBLE_EQ(ParseNumber("12", file, 1, "x"), 12.0);
  EXPECT_DOUBLE_EQ(ParseNumber("-3.25", file, 1, "x"), -3.25);
  EXPECT_DOUBLE_EQ(ParseNumber("+7", file, 1, "x"), 7.0);
  EXPECT_DOUBLE_EQ(ParseNumber("1e3", file, 1, "x"), 1000.0);
  EXPECT_TRUE(std::isnan(ParseNumber("NaN", file, 1, "x")));
  EXPECT_TRUE(std::isnan(ParseNumber("nan", file, 1, "x")));
}

TEST(TextIoTest, ParseNumberRefusesTextNamingFileLineAndField) {
  const std::filesystem::path file = "dir/gt.txt";
  for (const char* bad : {"abc", "", "1.5x", "inf", "1,5", "0x10"}) {
    const std::string message = DataErrorOf([&] { ParseNumber(bad, file, 7, "w"); });
    EXPECT_NE(message.find("dir/gt.txt:7:"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("w is not a number"), std::string::npos) << message;
  }
}

TEST(TextIoTest, ParseNumberRowSplitsAtCommasOrWhitespace) {
  const std::filesystem::path file = "r.txt";
  EXPECT_EQ(ParseNumberRow("1,2,3,4", file, 1, 4, 4), (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(ParseNumberRow("1\t2 3  4", file, 1, 4, 4),
            (std::vector<double>{1, 2, 3, 4}));
  const std::string count = DataErrorOf([&] {
    ParseNumberRow("1,2,3", file, 4, 4, 5, {"x", "y", "w", "h"});
  });
  EXPECT_NE(count.find("r.txt:4:"), std::string::npos) << count;
  EXPECT_NE(count.find("expected 4 to 5 fields, found 3"), std::string::npos) << count;
  const std::string field = DataErrorOf([&] {
    ParseNumberRow("1,2,x,4", file, 9, 4, 4, {"x", "y", "w", "h"});
  });
  EXPECT_NE(field.find("r.txt:9: w is not a number"), std::string::npos) << field;
}

TEST(TextIoTest, BoxFromXywh) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double box[4] = {1, 2, 3, 4};
  EXPECT_EQ(BoxFromXywh(box, "g.txt", 1), MaybeBox(Box{1, 2, 3, 4}));
  const double none[4] = {nan, nan, nan, nan};
  EXPECT_FALSE(BoxFromXywh(none, "g.txt", 1).has_value());
  const double mixed[4] = {1, nan, 3, 4};
  std::string message = DataErrorOf([&] { BoxFromXywh(mixed, "g.txt", 3); });
  EXPECT_NE(message.find("g.txt:3:"), std::string::npos) << message;
  // Negative, zero-size and far-off boxes are refused with the file and line.
  const double negative[4] = {10, 10, -5, 4};
  message = DataErrorOf([&] { BoxFromXywh(negative, "g.txt", 4); });
  EXPECT_NE(message.find("g.txt:4: a box needs a positive width and height, not -5 x 4"),
            std::string::npos)
      << message;
  const double flat[4] = {10, 10, 5, 0};
  message = DataErrorOf([&] { BoxFromXywh(flat, "g.txt", 5); });
  EXPECT_NE(message.find("g.txt:5: a box needs a positive width"), std::string::npos) << message;
  const double far[4] = {1e300, 10, 5, 5};
  message = DataErrorOf([&] { BoxFromXywh(far, "g.txt", 6); });
  EXPECT_NE(message.find("g.txt:6: a box coordinate of"), std::string::npos) << message;
  const double huge[4] = {0, 0, 5, 2e5};
  message = DataErrorOf([&] { BoxFromXywh(huge, "g.txt", 7); });
  EXPECT_NE(message.find("beyond any image"), std::string::npos) << message;
  const double off_image[4] = {-30, -20, 5, 5};  // outside the image but plausible: kept
  EXPECT_EQ(BoxFromXywh(off_image, "g.txt", 8), MaybeBox(Box{-30, -20, 5, 5}));
}

TEST(TextIoTest, FormatNumberIsShortAndRoundTrips) {
  EXPECT_EQ(FormatNumber(178), "178");
  EXPECT_EQ(FormatNumber(-3), "-3");
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(std::nan("")), "NaN");
  const double tricky = 0.1 + 0.2;
  EXPECT_EQ(ParseNumber(FormatNumber(tricky), "f", 1, "x"), tricky);
  EXPECT_EQ(JoinNumbers({1, 2.5, std::nan("")}), "1,2.5,NaN");
}

TEST(TextIoTest, RequireFiniteBoxRefusesNaNAndInfinity) {
  EXPECT_NO_THROW(RequireFiniteBox(Box{1, 2, 3, 4}, "W"));
  EXPECT_THROW(RequireFiniteBox(Box{std::nan(""), 2, 3, 4}, "W"), std::invalid_argument);
  EXPECT_THROW(
      RequireFiniteBox(Box{1, 2, 3, std::numeric_limits<double>::infinity()}, "W"),
      std::invalid_argument);
}

TEST(TextIoTest, WriteFileAtomicallyReplacesAndLeavesNoTemporaryFile) {
  TempDir dir;
  WriteFileAtomically(dir / "out.txt", "first\n");
  WriteFileAtomically(dir / "out.txt", "second\n");
  EXPECT_EQ(ReadFile(dir / "out.txt"), "second\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(TextIoTest, WriteFileAtomicallyIntoMissingFolderThrowsAndKeepsNothing) {
  TempDir dir;
  const std::string message =
      DataErrorOf([&] { WriteFileAtomically(dir / "no" / "out.txt", "x"); });
  EXPECT_NE(message.find("out.txt"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST(TextIoTest, WriteFileAtomicallyKeepsTheOldFileWhenTheRenameFails) {
  TempDir dir;
  // A folder where the file should go makes the rename fail.
  std::filesystem::create_directories(dir / "taken" / "child");
  const std::string message =
      DataErrorOf([&] { WriteFileAtomically(dir / "taken", "x"); });
  EXPECT_NE(message.find("taken"), std::string::npos) << message;
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken" / "child"));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1) << "the temporary file was left behind";
}

TEST(TextIoTest, IsFileAndIsFolder) {
  TempDir dir;
  WriteFile(dir / "f", "x");
  EXPECT_TRUE(IsFile(dir / "f"));
  EXPECT_FALSE(IsFolder(dir / "f"));
  EXPECT_TRUE(IsFolder(dir.path()));
  EXPECT_FALSE(IsFile(dir.path()));
  EXPECT_FALSE(IsFile(dir / "absent"));
}

}  // namespace
}  // namespace rgbd::tracking
