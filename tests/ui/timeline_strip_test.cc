// The timeline strip on its own: what it paints where, and where a click
// goes.
#include "ui/timeline_strip.h"

#include <gtest/gtest.h>

#include <QHelpEvent>
#include <QApplication>
#include <QSignalSpy>
#include <QToolTip>
// Mouse moves as real events (the offscreen platform does not make them).
#define QTEST_QPA_MOUSE_HANDLING
#include <QTest>
#include <cstdlib>

#include "annotation/annotation_track.h"
#include "annotation/timeline.h"

namespace rgbd::ui {
namespace {

using annotation::FrameAnnotation;
using annotation::Provenance;
using annotation::TimelineState;
using annotation::Visibility;

FrameAnnotation Frame(Visibility visibility, Provenance provenance, bool keyframe = false,
                      double confidence = annotation::kNoConfidence) {
  FrameAnnotation f;
  if (annotation::HasBox(visibility)) f.box = tracking::Box{1, 2, 10, 10};
  f.visibility = visibility;
  f.provenance = provenance;
  f.keyframe = keyframe;
  f.confidence = confidence;
  return f;
}

bool Near(QColor a, QColor b, int tolerance = 24) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
             std::abs(a.blue() - b.blue()) <=
         tolerance;
}

std::string Describe(QColor c) {
  return "rgb(" + std::to_string(c.red()) + "," + std::to_string(c.green()) + "," +
         std::to_string(c.blue()) + ")";
}

// Ten frames, one of each state (and a few not annotated).
annotation::AnnotationTrack TenFrames() {
  annotation::AnnotationTrack track(10);
  track.Set(0, Frame(Visibility::kVisible, Provenance::kManual, true));
  track.Set(1, Frame(Visibility::kVisible, Provenance::kAcceptedProposal));
  track.Set(2, Frame(Visibility::kFullyOccluded, Provenance::kManual));
  track.Set(3, Frame(Visibility::kOutOfView, Provenance::kManual));
  track.Set(4, Frame(Visibility::kPartlyOccluded, Provenance::kManual));
  track.Set(5, Frame(Visibility::kVisible, Provenance::kUnreviewedProposal, false, 0.5));
  track.Set(6, Frame(Visibility::kVisible, Provenance::kInterpolated));
  return track;
}

class TimelineStripTest : public ::testing::Test {
 protected:
  void SetUp() override {
    strip.resize(216, strip.sizeHint().height());  // 200 pixels of frames
    strip.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&strip));
  }
  QColor Pixel(int x, int y) { return QColor(strip.grab().toImage().pixel(x, y)); }
  // Below the keyframe marks, above the flag marks.
  int BandY() const { return strip.StateBand().center().y() + 2; }

  TimelineStrip strip;
};

TEST_F(TimelineStripTest, PaintsEachFramesStateAtItsX) {
  strip.SetTrack(TenFrames());
  const TimelineState expected[10] = {TimelineState::kConfirmed,
                                      TimelineState::kConfirmed,
                                      TimelineState::kOccluded,
                                      TimelineState::kAbsent,
                                      TimelineState::kPartlyOccluded,
                                      TimelineState::kProposed,
                                      TimelineState::kInterpolated,
                                      TimelineState::kUnreviewed,
                                      TimelineState::kUnreviewed,
                                      TimelineState::kUnreviewed};
  const QImage image = strip.grab().toImage();
  for (int i = 0; i < 10; ++i) {
    // 20 pixels a frame: frame i spans x 8 + 20 i ... 8 + 20 i + 19.
    EXPECT_EQ(strip.XOf(i), 8 + 20 * i + 10);
    const QColor got(image.pixel(strip.XOf(i), BandY()));
    EXPECT_EQ(got, TimelineStrip::ColorOf(expected[i]))
        << "frame " << i << ": " << Describe(got);
  }
  // The state colours are seven different colours.
  for (TimelineState a : annotation::AllTimelineStates()) {
    for (TimelineState b : annotation::AllTimelineStates()) {
      if (a == b) continue;
      EXPECT_FALSE(Near(TimelineStrip::ColorOf(a), TimelineStrip::ColorOf(b), 60));
    }
  }
  // A keyframe mark above frame 0, none above frame 1.
  const int mark_y = strip.StateBand().top() - 4;
  EXPECT_LT(QColor(image.pixel(strip.XOf(0), mark_y)).lightness(), 80);
  EXPECT_GT(QColor(image.pixel(strip.XOf(1), mark_y)).lightness(), 150);
}

TEST_F(TimelineStripTest, ShowsTheCurrentFrameAndFlaggedFrames) {
  strip.SetTrack(TenFrames());
  const int flag_y = strip.StateBand().bottom() + 5;
  EXPECT_FALSE(Near(Pixel(strip.XOf(8), flag_y), QColor(222, 52, 52), 60));
  strip.SetFlagged({8});
  EXPECT_TRUE(Near(Pixel(strip.XOf(8), flag_y), QColor(222, 52, 52), 60))
      << Describe(Pixel(strip.XOf(8), flag_y));
  EXPECT_FALSE(Near(Pixel(strip.XOf(7), flag_y), QColor(222, 52, 52), 60));

  const QColor before = Pixel(strip.XOf(3), BandY());
  strip.SetCurrent(3);
  EXPECT_EQ(strip.current(), 3);
  const QColor cursor = Pixel(strip.XOf(3), BandY());
  EXPECT_NE(cursor, before);
  EXPECT_LT(cursor.lightness(), 40);
  // An edit reaches the strip through UpdateFrames.
  annotation::AnnotationTrack track = TenFrames();
  track.Set(9, Frame(Visibility::kOutOfView, Provenance::kManual));
  strip.UpdateFrames(track, 9, 9);
  EXPECT_EQ(Pixel(strip.XOf(9), BandY()), TimelineStrip::ColorOf(TimelineState::kAbsent));
}

TEST_F(TimelineStripTest, AClickOrADragAsksForTheFrameUnderTheMouse) {
  strip.SetTrack(TenFrames());
  QSignalSpy requested(&strip, &TimelineStrip::frameRequested);
  QTest::mouseClick(&strip, Qt::LeftButton, {}, QPoint(strip.XOf(7), BandY()));
  ASSERT_EQ(requested.count(), 1);
  EXPECT_EQ(requested.at(0).at(0).toInt(), 7);
  // Past the ends: the first and the last frame.
  QTest::mouseClick(&strip, Qt::LeftButton, {}, QPoint(1, BandY()));
  QTest::mouseClick(&strip, Qt::LeftButton, {}, QPoint(strip.width() - 1, BandY()));
  ASSERT_EQ(requested.count(), 3);
  EXPECT_EQ(requested.at(1).at(0).toInt(), 0);
  EXPECT_EQ(requested.at(2).at(0).toInt(), 9);
  // A drag from frame 2 to frame 5 goes through the frames between, once each.
  requested.clear();
  QTest::mousePress(&strip, Qt::LeftButton, {}, QPoint(strip.XOf(2), BandY()));
  QTest::mouseMove(&strip, QPoint(strip.XOf(3), BandY()));
  QTest::mouseMove(&strip, QPoint(strip.XOf(3) + 2, BandY()));
  QTest::mouseMove(&strip, QPoint(strip.XOf(5), BandY()));
  QTest::mouseRelease(&strip, Qt::LeftButton, {}, QPoint(strip.XOf(5), BandY()));
  QList<int> frames;
  for (const auto& args : requested) frames << args.at(0).toInt();
  EXPECT_EQ(frames, (QList<int>{2, 3, 5}));
}

TEST_F(TimelineStripTest, WithMoreFramesThanPixelsASingleConfirmedFrameStaysVisible) {
  // 10,000 frames out of view in 200 pixels (50 frames a pixel), one of them
  // confirmed visible.
  annotation::AnnotationTrack track(10000);
  for (int i = 0; i < 10000; ++i) track.Set(i, Frame(Visibility::kOutOfView, Provenance::kManual));
  track.Set(5003, Frame(Visibility::kVisible, Provenance::kManual));
  strip.SetTrack(track);
  const QImage image = strip.grab().toImage();
  const int x = 8 + 5003 * 200 / 10000;  // column 100
  EXPECT_EQ(QColor(image.pixel(x, BandY())), TimelineStrip::ColorOf(TimelineState::kConfirmed));
  EXPECT_EQ(QColor(image.pixel(x - 1, BandY())), TimelineStrip::ColorOf(TimelineState::kAbsent));
  EXPECT_EQ(QColor(image.pixel(x + 1, BandY())), TimelineStrip::ColorOf(TimelineState::kAbsent));
  // A click on that column goes to its first frame.
  QSignalSpy requested(&strip, &TimelineStrip::frameRequested);
  QTest::mouseClick(&strip, Qt::LeftButton, {}, QPoint(x, BandY()));
  ASSERT_EQ(requested.count(), 1);
  EXPECT_EQ(requested.at(0).at(0).toInt(), 5000);
  EXPECT_EQ(strip.FrameAt(x + 1), 5050);
}

TEST_F(TimelineStripTest, TheTooltipNamesTheFrameUnderTheMouse) {
  strip.SetTrack(TenFrames());
  strip.SetFlagged({5});
  const QPoint at(strip.XOf(5), BandY());
  QHelpEvent help(QEvent::ToolTip, at, strip.mapToGlobal(at));
  QApplication::sendEvent(&strip, &help);
  EXPECT_TRUE(QToolTip::text().startsWith("Frame 6: proposed · confidence 0.50 · flagged"))
      << QToolTip::text().toStdString();
  QToolTip::hideText();
}

// A long sequence as an annotator would leave it, for a look at the
// aggregation (RGBD_UI_SCREENSHOTS=DIR saves it); the assertions check the
// runs' colours.
TEST_F(TimelineStripTest, ALongSequenceShowsItsRuns) {
  annotation::AnnotationTrack track(10000);
  for (int i = 0; i < 10000; ++i) {
    FrameAnnotation f = Frame(Visibility::kVisible, Provenance::kManual, i % 500 == 0);
    if (i >= 2000 && i < 2600) f = Frame(Visibility::kFullyOccluded, Provenance::kManual);
    if (i >= 4000 && i < 6000) {
      f = Frame(Visibility::kVisible, Provenance::kUnreviewedProposal, false,
                0.9 - 0.6 * (i - 4000) / 2000.0);
    }
    if (i >= 6000 && i < 7000) f = Frame(Visibility::kVisible, Provenance::kInterpolated);
    if (i >= 8000) f = FrameAnnotation{};
    track.Set(i, f);
  }
  track.Set(3000, Frame(Visibility::kOutOfView, Provenance::kManual));
  strip.resize(916, strip.sizeHint().height());  // 900 pixels, 11.1 frames each
  strip.SetTrack(track);
  strip.SetFlagged({1234, 7777});
  strip.SetCurrent(4500);
  if (qEnvironmentVariableIsSet("RGBD_UI_SCREENSHOTS")) {
    strip.grab().save(qEnvironmentVariable("RGBD_UI_SCREENSHOTS") + "/timeline_10000.png");
  }
  const QImage image = strip.grab().toImage();
  const auto state_at = [&](int frame) { return QColor(image.pixel(strip.XOf(frame), BandY())); };
  EXPECT_EQ(state_at(1000), TimelineStrip::ColorOf(TimelineState::kConfirmed));
  EXPECT_EQ(state_at(2300), TimelineStrip::ColorOf(TimelineState::kOccluded));
  // A single out-of-view frame among confirmed ones outranks nothing: hidden.
  EXPECT_EQ(state_at(3000), TimelineStrip::ColorOf(TimelineState::kConfirmed));
  EXPECT_EQ(state_at(5000), TimelineStrip::ColorOf(TimelineState::kProposed));
  EXPECT_EQ(state_at(6500), TimelineStrip::ColorOf(TimelineState::kInterpolated));
  EXPECT_EQ(state_at(9000), TimelineStrip::ColorOf(TimelineState::kUnreviewed));
}

}  // namespace
}  // namespace rgbd::ui
