#pragma once

#include <QColor>
#include <QWidget>

#include "tracking/eval/evaluation.h"

namespace rgbd::ui {

class ResultsModel;

// Per-frame overlap (0..1) and centre error of every loaded tracker, one pair
// of rows each, over the whole sequence; failure frames as bands coloured by
// type (I / II / III) behind the overlap; a line at the current frame. A
// click or drag picks a frame. Painted with QPainter; with more frames than
// pixels each pixel column shows the range of its frames, so painting is
// linear in the frames whatever the length.
class FailurePlot : public QWidget {
  Q_OBJECT

 public:
  explicit FailurePlot(const ResultsModel* model, QWidget* parent = nullptr);

  // Frames on the x axis (the sequence's length).
  void SetLength(int frames);
  void SetCurrentFrame(int frame);
  // The tracker whose name is drawn highlighted (the one the keys follow).
  void SetHighlighted(int index);
  int length() const { return length_; }

  // The frame under widget x (clamped to the frames); -1 without frames.
  int FrameAt(int x) const;
  // The widget x at the middle of `frame`.
  double XOf(int frame) const;

  static QColor TypeColor(tracking::FailureType type);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void frameClicked(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  QRect PlotRect() const;

  const ResultsModel* model_;
  int length_ = 0;
  int current_ = 0;
  int highlighted_ = 0;
};

}  // namespace rgbd::ui
