#include "annotation/annotation_session.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "annotation/annotation_io.h"
#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;

FrameAnnotation Manual(const Box& box, bool keyframe = false) {
  return {box, Visibility::kVisible, Provenance::kManual, keyframe};
}
FrameAnnotation Absent(Visibility visibility,
                       Provenance provenance = Provenance::kManual) {
  return {std::nullopt, visibility, provenance, false};
}
FrameAnnotation Unreviewed(const Box& box, double confidence) {
  return {box, Visibility::kVisible, Provenance::kUnreviewedProposal, false, confidence};
}

// Records every "frames changed" call.
struct ChangeLog {
  std::vector<std::pair<int, int>> calls;
  AnnotationSession::ChangeListener Listener() {
    return [this](int first, int last) { calls.emplace_back(first, last); };
  }
};

// A GUI updates its Undo / Redo actions from the listener: by then the
// history must already hold the edit (or the undo) that caused the call.
TEST(AnnotationSessionTest, ListenersSeeTheUpdatedHistory) {
  AnnotationSession session(AnnotationTrack(3));
  std::vector<std::pair<bool, bool>> seen;  // CanUndo, CanRedo at each call
  std::vector<std::string> labels;
  session.AddChangeListener([&](int, int) {
    seen.emplace_back(session.CanUndo(), session.CanRedo());
    labels.push_back(session.UndoLabel());
  });
  ASSERT_TRUE(session.SetFrame(1, Manual(Box{1, 2, 3, 4})));
  ASSERT_TRUE(session.Undo());
  ASSERT_TRUE(session.Redo());
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0], std::make_pair(true, false));   // after the edit
  EXPECT_EQ(seen[1], std::make_pair(false, true));   // after the undo
  EXPECT_EQ(seen[2], std::make_pair(true, false));   // after the redo
  EXPECT_FALSE(labels[0].empty());
  EXPECT_EQ(labels[0], labels[2]);
}

TEST(AnnotationSessionTest, SetFrameUndoRedoRestoreEachStateAndTellTheListener) {
  AnnotationSession session(AnnotationTrack(5));
  ChangeLog log;
  session.AddChangeListener(log.Listener());
  EXPECT_FALSE(session.CanUndo());
  EXPECT_TRUE(session.SetFrame(2, Manual(Box{1, 2, 3, 4})));
  EXPECT_TRUE(session.SetFrame(2, Manual(Box{5, 6, 7, 8})));
  EXPECT_EQ(session.UndoLabel(), "Set frame 2");
  ASSERT_TRUE(session.Undo());
  EXPECT_EQ(*session.At(2).box, (Box{1, 2, 3, 4}));
  ASSERT_TRUE(session.Undo());
  EXPECT_FALSE(session.At(2).IsAnnotated());
  EXPECT_FALSE(session.Undo());
  ASSERT_TRUE(session.Redo());
  EXPECT_EQ(*session.At(2).box, (Box{1, 2, 3, 4}));
  EXPECT_TRUE(session.CanRedo());
  EXPECT_EQ(log.calls, (std::vector<std::pair<int, int>>(5, {2, 2})));
}

TEST(AnnotationSessionTest, AnEditThatChangesNothingIsNoUndoStep) {
  AnnotationSession session(AnnotationTrack(3));
  ChangeLog log;
  session.AddChangeListener(log.Listener());
  session.SetFrame(0, Manual(Box{1, 2, 3, 4}));
  EXPECT_FALSE(session.SetFrame(0, Manual(Box{1, 2, 3, 4})));
  EXPECT_FALSE(session.Clear(1, 2));  // nothing annotated there
  ASSERT_TRUE(session.Undo());
  EXPECT_FALSE(session.CanUndo());
  EXPECT_EQ(log.calls.size(), 2u);
}

TEST(AnnotationSessionTest, ANewEditDropsTheRedoSteps) {
  AnnotationSession session(AnnotationTrack(3));
  session.SetFrame(0, Manual(Box{1, 2, 3, 4}));
  session.Undo();
  ASSERT_TRUE(session.CanRedo());
  session.SetFrame(1, Manual(Box{1, 2, 3, 4}));
  EXPECT_FALSE(session.CanRedo());
  EXPECT_FALSE(session.Redo());
  EXPECT_FALSE(session.At(0).IsAnnotated());
}

TEST(AnnotationSessionTest, SetRangeAndClearAreOneUndoStepEach) {
  AnnotationSession session(AnnotationTrack(10));
  ChangeLog log;
  const int id = session.AddChangeListener(log.Listener());
  std::vector<FrameAnnotation> frames;
  for (int i = 0; i < 4; ++i) frames.push_back(Manual(Box{double(i), 0, 5, 5}));
  ASSERT_TRUE(session.SetRange(3, frames, "Tracker run"));
  EXPECT_EQ(session.track().CountAnnotated(), 4);
  EXPECT_EQ(log.calls.back(), std::make_pair(3, 6));
  ASSERT_TRUE(session.Clear(0, 9));
  EXPECT_EQ(session.track().CountAnnotated(), 0);
  EXPECT_EQ(session.UndoLabel(), "Clear frames 0-9");
  EXPECT_EQ(log.calls.back(), std::make_pair(3, 6));  // only the frames that changed
  session.Undo();
  EXPECT_EQ(session.track().CountAnnotated(), 4);
  EXPECT_EQ(session.UndoLabel(), "Tracker run");
  session.RemoveChangeListener(id);
  session.Undo();
  EXPECT_EQ(session.track().CountAnnotated(), 0);
  EXPECT_EQ(log.calls.size(), 3u);  // removed listeners hear nothing
}

TEST(AnnotationSessionTest, BadEditsThrowAndChangeNothing) {
  AnnotationSession session(AnnotationTrack(3));
  EXPECT_THROW(
      session.SetFrame(
          0, {Box{1, 1, 5, 5}, Visibility::kFullyOccluded, Provenance::kManual, false}),
      std::invalid_argument);
  EXPECT_THROW(session.SetFrame(3, Manual(Box{1, 1, 5, 5})), std::out_of_range);
  EXPECT_THROW(session.SetRange(2, {Manual(Box{1, 1, 5, 5}), Manual(Box{1, 1, 5, 5})}),
               std::out_of_range);
  // One bad frame in a range: none of the range is applied.
  EXPECT_THROW(session.SetRange(0, {Manual(Box{1, 1, 5, 5}), Manual(Box{1, 1, 0, 5})}),
               std::invalid_argument);
  EXPECT_EQ(session.track().CountAnnotated(), 0);
  EXPECT_FALSE(session.CanUndo());
  EXPECT_FALSE(session.IsDirty());
}

TEST(AnnotationSessionTest,
     ProposalsNeverOverwriteConfirmedFramesAndKeepTheirConfidence) {
  AnnotationSession session(AnnotationTrack(6));
  session.SetFrame(0, Manual(Box{0, 0, 10, 10}, true));
  session.SetFrame(
      1, {Box{1, 0, 10, 10}, Visibility::kVisible, Provenance::kAcceptedProposal, false});
  session.SetFrame(2, Absent(Visibility::kFullyOccluded));
  session.SetFrame(3, Unreviewed(Box{3, 0, 10, 10}, 0.2));
  session.SetFrame(
      4, {Box{4, 0, 10, 10}, Visibility::kVisible, Provenance::kInterpolated, false});
  const AnnotationTrack before = session.track();

  std::vector<Proposal> run;
  for (int i = 0; i < 6; ++i) run.push_back({Box{100.0 + i, 0, 10, 10}, 0.5 + 0.1 * i});
  run[5].box.reset();  // lost
  EXPECT_EQ(session.ApplyProposals(0, run), 3);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(session.At(i), before.At(i)) << "confirmed frame " << i;
  for (int i = 3; i < 5; ++i) {
    EXPECT_EQ(session.At(i).provenance, Provenance::kUnreviewedProposal);
    EXPECT_EQ(*session.At(i).box, (Box{100.0 + i, 0, 10, 10}));
    EXPECT_DOUBLE_EQ(session.At(i).confidence, 0.5 + 0.1 * i);
  }
  EXPECT_EQ(session.At(5).visibility, Visibility::kFullyOccluded);
  EXPECT_FALSE(session.At(5).box.has_value());
  EXPECT_DOUBLE_EQ(session.At(5).confidence, 1.0);

  session.Undo();  // the whole run is one step
  EXPECT_EQ(session.track(), before);
  session.Redo();
  session.AcceptProposals(0, 5);
  EXPECT_EQ(session.ApplyProposals(0, run), 0);  // everything is confirmed now
  EXPECT_EQ(session.UndoLabel(), "Accept proposals 0-5");
  EXPECT_THROW(session.ApplyProposals(4, run), std::out_of_range);
}

TEST(AnnotationSessionTest, ApplyTrackKeepsConfirmedFramesAndIsOneJournaledUndoStep) {
  test::TempDir dir;
  const auto file = dir / "seq.rgbdann";
  AnnotationSession session = AnnotationSession::Open(file, 6);
  session.SetFrame(0, Manual(Box{1, 1, 5, 5}, /*keyframe=*/true));
  session.SetFrame(2, Unreviewed(Box{9, 9, 5, 5}, 0.5));
  session.SetFrame(3, {std::nullopt, Visibility::kVisible, Provenance::kNone, true});
  session.SetFrame(4, Absent(Visibility::kOutOfView));
  const std::string undo_before = session.UndoLabel();
  AnnotationTrack projected(6);
  const auto proposal = [](std::optional<Box> box, Visibility v) {
    return FrameAnnotation{box, v, Provenance::kUnreviewedProposal, false};
  };
  for (int i = 0; i < 5; ++i) projected.Set(i, proposal(Box{2.0 + i, 2, 5, 5}, Visibility::kPartlyOccluded));
  // Frame 5 is left unannotated (no pose): the session's frame stays.
  const int changed = session.ApplyTrack(projected, "Project from camera poses");
  // Frames 1, 2 and 3; 0 and 4 are confirmed.
  EXPECT_EQ(changed, 3);
  EXPECT_EQ(*session.At(0).box, (Box{1, 1, 5, 5}));
  EXPECT_EQ(session.At(1), projected.At(1));
  EXPECT_EQ(session.At(2).visibility, Visibility::kPartlyOccluded);
  EXPECT_TRUE(session.At(3).keyframe);  // its flag is kept
  EXPECT_EQ(*session.At(3).box, (Box{5, 2, 5, 5}));
  EXPECT_EQ(session.At(4).visibility, Visibility::kOutOfView);
  EXPECT_FALSE(session.At(5).IsAnnotated());
  EXPECT_EQ(session.UndoLabel(), "Project from camera poses");
  EXPECT_EQ(session.ApplyTrack(projected, "again"), 0);  // nothing new: no step
  EXPECT_EQ(session.UndoLabel(), "Project from camera poses");
  {
    // Journaled: a crash now loses nothing.
    const Recovery recovery = Recover(file);
    EXPECT_EQ(recovery.track.At(1), projected.At(1));
  }
  ASSERT_TRUE(session.Undo());
  EXPECT_FALSE(session.At(1).IsAnnotated());
  EXPECT_EQ(*session.At(2).box, (Box{9, 9, 5, 5}));
  EXPECT_EQ(session.UndoLabel(), undo_before);
  EXPECT_THROW(session.ApplyTrack(AnnotationTrack(5), "x"), std::invalid_argument);
}

TEST(AnnotationSessionTest, AcceptProposalsWithAThresholdLeavesLowAndMissingConfidences) {
  AnnotationSession session(AnnotationTrack(4));
  session.ApplyProposals(0,
                         {{Box{0, 0, 5, 5}, 0.9},
                          {Box{0, 0, 5, 5}, 0.69},
                          {Box{0, 0, 5, 5}, NAN},
                          {Box{0, 0, 5, 5}, 0.7}});
  EXPECT_EQ(session.AcceptProposals(0, 3, 0.7), 2);
  EXPECT_EQ(session.At(0).provenance, Provenance::kAcceptedProposal);
  EXPECT_EQ(session.At(1).provenance, Provenance::kUnreviewedProposal);
  EXPECT_EQ(session.At(2).provenance, Provenance::kUnreviewedProposal);
  EXPECT_EQ(session.At(3).provenance, Provenance::kAcceptedProposal);
  EXPECT_DOUBLE_EQ(session.At(3).confidence, 0.7);
  EXPECT_EQ(session.AcceptProposals(0, 3), 2);
}

TEST(AnnotationSessionTest, InterpolatesLinearlyBetweenConfirmedBoxesAsOneStep) {
  AnnotationSession session(AnnotationTrack(8));
  session.SetFrame(1, Manual(Box{10, 20, 30, 40}, true));
  session.SetFrame(5, Manual(Box{50, 20, 10, 80}, true));
  session.SetFrame(3, Unreviewed(Box{0, 0, 1, 1}, 0.1));  // replaced
  ChangeLog log;
  session.AddChangeListener(log.Listener());
  std::string why;
  ASSERT_TRUE(session.Interpolate(1, 5, &why)) << why;
  EXPECT_EQ(log.calls, (std::vector<std::pair<int, int>>{{2, 4}}));
  EXPECT_EQ(*session.At(2).box, (Box{20, 20, 25, 50}));
  EXPECT_EQ(*session.At(3).box, (Box{30, 20, 20, 60}));
  EXPECT_EQ(*session.At(4).box, (Box{40, 20, 15, 70}));
  for (int k = 2; k <= 4; ++k) {
    EXPECT_EQ(session.At(k).provenance, Provenance::kInterpolated);
    EXPECT_EQ(session.At(k).visibility, Visibility::kVisible);
    EXPECT_FALSE(session.At(k).HasConfidence());
  }
  EXPECT_EQ(session.UndoLabel(), "Interpolate frames 1-5");
  session.Undo();
  EXPECT_EQ(session.At(3).provenance, Provenance::kUnreviewedProposal);
  EXPECT_FALSE(session.At(2).IsAnnotated());
}

TEST(AnnotationSessionTest, InterpolationKeepsConfirmedFramesBetweenAndBendsThroughThem) {
  AnnotationSession session(AnnotationTrack(5));
  session.SetFrame(0, Manual(Box{0, 0, 10, 10}));
  session.SetFrame(
      2, {Box{20, 0, 10, 10}, Visibility::kPartlyOccluded, Provenance::kManual, false});
  session.SetFrame(4, Manual(Box{20, 40, 10, 10}));
  ASSERT_TRUE(session.Interpolate(0, 4));
  EXPECT_EQ(*session.At(1).box, (Box{10, 0, 10, 10}));
  EXPECT_EQ(*session.At(2).box, (Box{20, 0, 10, 10}));  // untouched
  EXPECT_EQ(session.At(2).provenance, Provenance::kManual);
  EXPECT_EQ(*session.At(3).box, (Box{20, 20, 10, 10}));
  EXPECT_EQ(session.At(1).visibility,
            Visibility::kPartlyOccluded);  // an anchor is partly occluded
}

TEST(AnnotationSessionTest, InterpolationNeverCrossesAFrameWithoutABox) {
  const Visibility absent[] = {Visibility::kFullyOccluded, Visibility::kOutOfView};
  for (Visibility visibility : absent) {
    for (Provenance provenance : {Provenance::kManual, Provenance::kUnreviewedProposal}) {
      AnnotationSession session(AnnotationTrack(6));
      session.SetFrame(0, Manual(Box{0, 0, 10, 10}, true));
      session.SetFrame(3, Absent(visibility, provenance));
      session.SetFrame(5, Manual(Box{50, 0, 10, 10}, true));
      const AnnotationTrack before = session.track();
      std::string why;
      EXPECT_FALSE(session.Interpolate(0, 5, &why));
      EXPECT_NE(why.find("frame 3"), std::string::npos) << why;
      EXPECT_EQ(session.track(), before);
      EXPECT_EQ(session.UndoLabel(), "Set frame 5");  // no step was added
      EXPECT_FALSE(session.Interpolate(0, 3));        // frame 3 is no end either
      // The span before the gap can still be filled.
      session.SetFrame(2, Manual(Box{20, 0, 10, 10}));
      EXPECT_TRUE(session.Interpolate(0, 2));
      EXPECT_EQ(*session.At(1).box, (Box{10, 0, 10, 10}));
    }
  }
}

TEST(AnnotationSessionTest, InterpolationRefusesUnconfirmedEndsBadRangesAndNothingToDo) {
  AnnotationSession session(AnnotationTrack(6));
  session.SetFrame(0, Manual(Box{0, 0, 10, 10}));
  session.SetFrame(1, Manual(Box{1, 0, 10, 10}));
  session.SetFrame(4, Unreviewed(Box{4, 0, 10, 10}, 0.9));
  std::string why;
  EXPECT_FALSE(session.Interpolate(0, 4, &why));
  EXPECT_NE(why.find("frame 4"), std::string::npos) << why;
  EXPECT_FALSE(session.Interpolate(0, 1, &why));
  EXPECT_NE(why.find("no frame"), std::string::npos) << why;
  EXPECT_FALSE(session.Interpolate(1, 0));
  EXPECT_FALSE(session.Interpolate(0, 6));
  EXPECT_FALSE(session.Interpolate(-1, 1));
  EXPECT_EQ(session.UndoLabel(), "Set frame 4");
}

TEST(AnnotationSessionTest, DirtyFlagFollowsTheSavedState) {
  test::TempDir dir;
  AnnotationSession session(AnnotationTrack(4));
  EXPECT_FALSE(session.IsDirty());
  session.SetFrame(0, Manual(Box{0, 0, 5, 5}));
  EXPECT_TRUE(session.IsDirty());
  session.Undo();
  EXPECT_FALSE(session.IsDirty());
  session.Redo();
  EXPECT_THROW(session.Save(), std::logic_error);  // no file yet
  session.SaveAs(dir / "seq.rgbdann");
  EXPECT_FALSE(session.IsDirty());
  EXPECT_EQ(ReadAnnotation(dir / "seq.rgbdann"), session.track());
  session.SetFrame(1, Manual(Box{0, 0, 5, 5}));
  EXPECT_TRUE(session.IsDirty());
  session.Undo();
  EXPECT_FALSE(session.IsDirty());
  session.Undo();  // before the save
  EXPECT_TRUE(session.IsDirty());
  session.SetFrame(2, Manual(Box{0, 0, 5, 5}));  // the saved state is now out of reach
  session.Undo();
  EXPECT_TRUE(session.IsDirty());
  session.Save();
  EXPECT_FALSE(session.IsDirty());
  EXPECT_EQ(ReadAnnotation(dir / "seq.rgbdann"), session.track());
}

TEST(AnnotationSessionTest, ReviewFlagsAreSavedWithTheTrackButAreNotUndoSteps) {
  test::TempDir dir;
  const auto file = dir / "seq.rgbdann";
  {
    AnnotationSession session = AnnotationSession::Open(file, 4);
    session.SetFrame(0, Manual(Box{0, 0, 5, 5}));
    session.Save();
    EXPECT_TRUE(session.SetReviewFlags(
        {{2, FlagKind::kSizeSpike, "width 2.00x", FlagStatus::kOpen},
         {3, FlagKind::kOverlapJump, "IoU 0.10", FlagStatus::kOpen}}));
    EXPECT_TRUE(session.IsDirty());
    EXPECT_FALSE(session.SetReviewFlags(session.reviewFlags()));  // the same
    EXPECT_THROW(session.SetReviewFlags({{4, FlagKind::kSizeSpike, "", FlagStatus::kOpen}}),
                 std::invalid_argument);
    session.Save();
    EXPECT_FALSE(session.IsDirty());
    EXPECT_TRUE(session.SetFlagStatus(1, FlagStatus::kDismissed));
    EXPECT_FALSE(session.SetFlagStatus(1, FlagStatus::kDismissed));
    EXPECT_THROW(session.SetFlagStatus(2, FlagStatus::kOpen), std::out_of_range);
    EXPECT_TRUE(session.IsDirty());
    EXPECT_EQ(session.UndoLabel(), "Set frame 0");  // no undo step of its own
    session.Save();
  }
  const AnnotationSession reopened = AnnotationSession::Open(file, 4);
  ASSERT_EQ(reopened.reviewFlags().size(), 2u);
  EXPECT_EQ(reopened.reviewFlags()[0].status, FlagStatus::kOpen);
  EXPECT_EQ(reopened.reviewFlags()[1].status, FlagStatus::kDismissed);
  EXPECT_FALSE(reopened.IsDirty());
}

TEST(AnnotationSessionTest, NavigationFindsUnreviewedFramesAndKeyframes) {
  AnnotationSession session(AnnotationTrack(8));
  std::vector<FrameAnnotation> frames(8, Manual(Box{0, 0, 5, 5}));
  frames[2] = Unreviewed(Box{0, 0, 5, 5}, 0.5);
  frames[4].keyframe = true;
  frames[5] = FrameAnnotation{};
  frames[6] = {Box{0, 0, 5, 5}, Visibility::kVisible, Provenance::kInterpolated, false};
  frames[7].keyframe = true;
  frames[0].keyframe = true;
  session.SetRange(0, frames);
  EXPECT_EQ(session.NextUnreviewed(-1), 2);
  EXPECT_EQ(session.NextUnreviewed(2), 5);
  EXPECT_EQ(session.NextUnreviewed(5), 6);
  EXPECT_EQ(session.NextUnreviewed(6), std::nullopt);
  EXPECT_EQ(session.PrevUnreviewed(5), 2);
  EXPECT_EQ(session.PrevUnreviewed(2), std::nullopt);
  EXPECT_EQ(session.NextKeyframe(0), 4);
  EXPECT_EQ(session.NextKeyframe(4), 7);
  EXPECT_EQ(session.NextKeyframe(7), std::nullopt);
  EXPECT_EQ(session.PrevKeyframe(7), 4);
  EXPECT_EQ(session.PrevKeyframe(4), 0);
  EXPECT_EQ(session.PrevKeyframe(0), std::nullopt);
  EXPECT_EQ(session.PrevKeyframe(100), 7);
}

TEST(AnnotationSessionTest, OpenStartsANewFileSavesItAndReopensIt) {
  test::TempDir dir;
  const auto file = dir / "seq.rgbdann";
  {
    AnnotationSession session = AnnotationSession::Open(file, 5);
    EXPECT_FALSE(session.IsDirty());
    EXPECT_EQ(session.Length(), 5);
    session.SetFrame(1, Manual(Box{1, 2, 3, 4}));
    EXPECT_TRUE(HasJournal(file));
    session.Save();
    EXPECT_FALSE(HasJournal(file));
  }
  AnnotationSession reopened = AnnotationSession::Open(file, -1);
  EXPECT_EQ(*reopened.At(1).box, (Box{1, 2, 3, 4}));
  EXPECT_FALSE(reopened.IsDirty());
  EXPECT_THROW(AnnotationSession::Open(file, 6), tracking::DataError);
  EXPECT_THROW(AnnotationSession::Open(dir / "none.rgbdann", -1), tracking::DataError);
}

}  // namespace
}  // namespace rgbd::annotation
