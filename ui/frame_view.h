#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/depth_colormap.h"
#include "tracking/core/rgbd_frame.h"

namespace rgbd::ui {

// The colour of the ground truth box wherever it is drawn.
inline const QColor kGroundTruthColor(80, 230, 80);

// A box drawn over the frame: ground truth, a tracker's result, a proposal.
struct BoxOverlay {
  tracking::Box box;
  QColor color = Qt::green;
  QString label;
  bool dashed = false;
  // In compare mode: -1 both panes, 0 the left one, 1 the right one.
  int pane = -1;
};

// One line of the key drawn in a corner of the frame: whose box is which.
struct LegendEntry {
  QColor color;
  QString text;
  bool dashed = false;
  // As BoxOverlay::pane.
  int pane = -1;
};

// Shows one RGBD frame as colour, colour-mapped depth, a blend of both, or
// both side by side; zooms with the wheel about the cursor, pans with the
// middle or right button, and reports the pixel and depth under the cursor.
//
// When editable, it also edits one box, the current frame's annotation: a
// left drag on empty space draws a new box, a drag inside the box moves it
// and a drag on one of its 8 handles resizes it. The view only shows the
// drag; each finished drag is reported once by boxEdited() (in image
// coordinates, whole pixels, inside the image) and the owner decides what to
// keep by calling SetEditBox.
class FrameView : public QWidget {
  Q_OBJECT

 public:
  enum class Mode { kColor, kDepth, kBlend, kSideBySide };

  explicit FrameView(QWidget* parent = nullptr);

  void SetFrame(std::shared_ptr<const tracking::RgbdFrame> frame);
  // Shown instead of a frame, e.g. when a frame could not be read.
  void SetMessage(const QString& message);
  void SetOverlays(std::vector<BoxOverlay> overlays);
  // The key drawn in the top-left corner (of each pane in compare mode).
  void SetLegend(std::vector<LegendEntry> legend);
  const std::vector<LegendEntry>& legend() const { return legend_; }
  // Compare mode: the frame shown twice side by side (in the current mode's
  // image; colour in side-by-side mode), each pane with its own overlays,
  // so that two trackers can be seen on the same frame.
  void SetComparePanes(bool compare);
  bool comparePanes() const { return compare_; }
  void SetMode(Mode mode);
  Mode mode() const { return mode_; }
  // Fixes the depth colour map range; by default it follows each frame.
  void SetDepthRange(const tracking::DepthRange& range);
  const tracking::DepthRange& depthRange() const { return depth_range_; }

  // Zoom factor in screen pixels per image pixel.
  double zoom() const { return zoom_; }
  // Fits the frame into the widget (the default until the user zooms).
  void ZoomToFit();
  // Maps a widget position to image coordinates of the colour frame; in
  // side-by-side mode both halves map onto the same image.
  QPointF WidgetToImage(const QPointF& widget_pos) const;
  // The inverse of WidgetToImage (onto the left half side by side or in
  // compare mode).
  QPointF ImageToWidget(const QPointF& image_pos) const;

  // Whether left drags edit the box (off by default: nothing to annotate).
  void SetEditable(bool editable);
  bool editable() const { return editable_; }
  // The box being edited, drawn with its handles; dashed in the proposal
  // colour when it is a tracker's proposal nobody has reviewed. None: the
  // frame has no box, and a drag draws one.
  void SetEditBox(std::optional<tracking::Box> box, bool proposal = false);
  const std::optional<tracking::Box>& editBox() const { return edit_box_; }

 signals:
  // The image position under the cursor and the depth there in mm (0 when
  // missing); `inside` is false when the cursor left the image.
  void cursorMoved(QPointF image_pos, int depth_mm, bool inside);
  // A mouse edit (draw, move or resize) finished with `box`.
  void boxEdited(tracking::Box box);
  // The box as it is being drawn, moved or resized, on every mouse move of
  // a drag (for live feedback; boxEdited still reports the end of the drag).
  void boxDragged(tracking::Box box);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void RebuildImage();
  QSize ContentSize() const;  // image size, doubled in width side by side
  void DrawLegend(QPainter& painter) const;
  void DrawOverlays(QPainter& painter, double x_offset, int pane) const;
  void DrawKey(QPainter& painter, int pane) const;
  bool TwoPanes() const { return mode_ == Mode::kSideBySide || compare_; }
  void DrawEditBox(QPainter& painter, double x_offset) const;
  // Follows a left drag to image position `p`.
  void UpdateDrag(const QPointF& p);
  // Handle positions in image coordinates, with the edges each one moves.
  std::vector<std::pair<QPointF, int>> Handles(const tracking::Box& box) const;
  // The box with corners at whole pixels, inside the image; none when it has
  // no area left.
  std::optional<tracking::Box> Normalized(double left, double top, double right,
                                          double bottom) const;

  std::shared_ptr<const tracking::RgbdFrame> frame_;
  QString message_;
  std::vector<BoxOverlay> overlays_;
  std::vector<LegendEntry> legend_;
  bool compare_ = false;
  Mode mode_ = Mode::kColor;
  bool fixed_depth_range_ = false;
  tracking::DepthRange depth_range_;
  QImage image_;  // what is drawn, in content coordinates

  double zoom_ = 1.0;
  QPointF origin_;  // widget position of the content's top-left corner
  bool fit_ = true;
  bool panning_ = false;
  QPointF pan_start_;

  enum class Drag { kNone, kDraw, kMove, kResize };
  bool editable_ = false;
  std::optional<tracking::Box> edit_box_;
  bool edit_is_proposal_ = false;
  Drag drag_ = Drag::kNone;
  int drag_edges_ = 0;              // kLeft | kRight | ... for a resize
  QPointF drag_start_;              // image position where the drag began
  std::optional<tracking::Box> drag_original_;  // the box before the drag
};

}  // namespace rgbd::ui
