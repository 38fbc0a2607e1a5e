#pragma once

#include <QColor>
#include <QWidget>
#include <set>
#include <vector>

#include "annotation/annotation_track.h"
#include "annotation/timeline.h"

namespace rgbd::ui {

// A strip under the frame view that shows the whole sequence at once: one
// colour a frame for its review state (annotation::TimelineState), marks on
// keyframes and flagged frames, a sparkline of the tracker's confidence, the
// current frame, and a legend. With more frames than pixels each pixel
// column shows the most important state among its frames
// (annotation::SummarizeTimeline), so painting costs one rectangle a column
// however long the sequence. A click or a drag asks for the frame under the
// mouse (frameRequested); the owner moves the current frame and calls
// SetCurrent.
class TimelineStrip : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineStrip(QWidget* parent = nullptr);

  // Shows `track`: the strip keeps what it needs of every frame.
  void SetTrack(const annotation::AnnotationTrack& track);
  // Frames [first, last] of `track` (the one last given to SetTrack) changed.
  void UpdateFrames(const annotation::AnnotationTrack& track, int first, int last);
  // `length` frames, none annotated (a sequence without an annotation);
  // 0 clears the strip.
  void SetLength(int length);
  int length() const { return static_cast<int>(frames_.size()); }
  void SetCurrent(int frame);
  int current() const { return current_; }
  // Frames marked for another look (from a review of the ground truth).
  void SetFlagged(std::set<int> flagged);
  const std::set<int>& flagged() const { return flagged_; }

  // The frame under widget x (clamped to the sequence); -1 without frames.
  int FrameAt(int x) const;
  // The widget x of a frame's centre.
  int XOf(int frame) const;
  // The rows of the strip, in widget coordinates.
  QRect StateBand() const;
  QRect SparklineBand() const;

  static QColor ColorOf(annotation::TimelineState state);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  // The user clicked or dragged onto `frame`.
  void frameRequested(int frame);

 protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  // The area the frames span, in widget coordinates.
  QRect Track() const;
  // The columns for the current width (recomputed after a change).
  const std::vector<annotation::TimelineColumn>& Columns() const;
  // The x span [x0, x1) of column `c` of `count`.
  std::pair<int, int> ColumnSpan(int c, int count) const;
  void Invalidate();
  void RequestFrameAt(int x);
  QString ToolTipAt(int x) const;
  void DrawLegend(QPainter& painter) const;

  std::vector<annotation::TimelineFrame> frames_;
  std::set<int> flagged_;
  int current_ = -1;
  int last_requested_ = -1;
  bool dragging_ = false;
  mutable std::vector<annotation::TimelineColumn> columns_;
  mutable bool columns_valid_ = false;
};

}  // namespace rgbd::ui
