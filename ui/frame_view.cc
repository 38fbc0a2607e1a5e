#include "ui/frame_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ui/image_convert.h"

namespace rgbd::ui {
namespace {

constexpr double kMinZoom = 0.05;
constexpr double kMaxZoom = 40.0;
constexpr int kLegendWidth = 18;
// Handles are this many screen pixels from their centre, whatever the zoom.
constexpr double kHandleRadius = 5.0;
constexpr int kLeft = 1;
constexpr int kRight = 2;
constexpr int kTop = 4;
constexpr int kBottom = 8;
const QColor kEditColor(255, 210, 0);
const QColor kProposalColor(255, 90, 255);

}  // namespace

FrameView::FrameView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAutoFillBackground(false);
}

void FrameView::SetFrame(std::shared_ptr<const tracking::RgbdFrame> frame) {
  const QSize old_size = ContentSize();
  frame_ = std::move(frame);
  message_.clear();
  if (frame_ && !fixed_depth_range_ && !frame_->depth.empty()) {
    depth_range_ = tracking::AutoDepthRange(frame_->depth);
  }
  RebuildImage();
  if (fit_ || ContentSize() != old_size) ZoomToFit();
  update();
}

void FrameView::SetMessage(const QString& message) {
  frame_.reset();
  message_ = message;
  image_ = QImage();
  update();
}

void FrameView::SetOverlays(std::vector<BoxOverlay> overlays) {
  overlays_ = std::move(overlays);
  update();
}

void FrameView::SetLegend(std::vector<LegendEntry> legend) {
  legend_ = std::move(legend);
  update();
}

void FrameView::SetComparePanes(bool compare) {
  if (compare == compare_) return;
  compare_ = compare;
  RebuildImage();
  ZoomToFit();
  update();
}

void FrameView::SetMode(Mode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  RebuildImage();
  ZoomToFit();
  update();
}

void FrameView::SetDepthRange(const tracking::DepthRange& range) {
  fixed_depth_range_ = true;
  depth_range_ = range;
  RebuildImage();
  update();
}

void FrameView::RebuildImage() {
  if (!frame_ || frame_->color.empty()) {
    image_ = QImage();
    return;
  }
  const cv::Mat& color = frame_->color;
  // Colourised only when shown: it was a fifth of the GUI thread's work per
  // frame in colour mode (bench/gui_latency_bench.cc).
  const bool depth_shown =
      mode_ == Mode::kDepth || mode_ == Mode::kBlend || (mode_ == Mode::kSideBySide && !compare_);
  cv::Mat depth_bgr;
  if (depth_shown) {
    depth_bgr = frame_->depth.empty() ? cv::Mat(color.size(), CV_8UC3, cv::Scalar::all(0))
                                      : tracking::ColorizeDepth(frame_->depth, depth_range_);
  }
  cv::Mat shown;
  switch (mode_) {
    case Mode::kColor:
      shown = color;
      break;
    case Mode::kDepth:
      shown = depth_bgr;
      break;
    case Mode::kBlend:
      cv::addWeighted(color, 0.5, depth_bgr, 0.5, 0.0, shown);
      break;
    case Mode::kSideBySide:
      if (compare_) {
        shown = color;
      } else {
        cv::hconcat(color, depth_bgr, shown);
      }
      break;
  }
  if (compare_) cv::hconcat(cv::Mat(shown), cv::Mat(shown), shown);
  image_ = BgrToQImage(shown);
}

QSize FrameView::ContentSize() const {
  if (!frame_ || frame_->color.empty()) return {};
  const int width = frame_->color.cols * (TwoPanes() ? 2 : 1);
  return {width, frame_->color.rows};
}

void FrameView::ZoomToFit() {
  fit_ = true;
  const QSize content = ContentSize();
  if (content.isEmpty()) return;
  const double available_width = std::max(1, width() - kLegendWidth * 3);
  zoom_ = std::min(available_width / content.width(),
                   static_cast<double>(height()) / content.height());
  zoom_ = std::clamp(zoom_, kMinZoom, kMaxZoom);
  origin_ = QPointF((width() - kLegendWidth * 3 - content.width() * zoom_) / 2.0,
                    (height() - content.height() * zoom_) / 2.0);
  update();
}

QPointF FrameView::WidgetToImage(const QPointF& widget_pos) const {
  QPointF p = (widget_pos - origin_) / zoom_;
  if (TwoPanes() && frame_ && p.x() >= frame_->color.cols) {
    p.setX(p.x() - frame_->color.cols);
  }
  return p;
}

QPointF FrameView::ImageToWidget(const QPointF& image_pos) const {
  return image_pos * zoom_ + origin_;
}

void FrameView::SetEditable(bool editable) {
  editable_ = editable;
  if (!editable_) drag_ = Drag::kNone;
}

void FrameView::SetEditBox(std::optional<tracking::Box> box, bool proposal) {
  edit_box_ = box;
  edit_is_proposal_ = proposal;
  drag_ = Drag::kNone;
  update();
}

std::vector<std::pair<QPointF, int>> FrameView::Handles(const tracking::Box& b) const {
  const double cx = b.CenterX();
  const double cy = b.CenterY();
  return {{{b.x, b.y}, kLeft | kTop},           {{cx, b.y}, kTop},
          {{b.Right(), b.y}, kRight | kTop},    {{b.Right(), cy}, kRight},
          {{b.Right(), b.Bottom()}, kRight | kBottom}, {{cx, b.Bottom()}, kBottom},
          {{b.x, b.Bottom()}, kLeft | kBottom}, {{b.x, cy}, kLeft}};
}

std::optional<tracking::Box> FrameView::Normalized(double left, double top, double right,
                                                   double bottom) const {
  if (!frame_ || frame_->color.empty()) return std::nullopt;
  if (left > right) std::swap(left, right);
  if (top > bottom) std::swap(top, bottom);
  const double cols = frame_->color.cols;
  const double rows = frame_->color.rows;
  left = std::clamp(std::round(left), 0.0, cols);
  right = std::clamp(std::round(right), 0.0, cols);
  top = std::clamp(std::round(top), 0.0, rows);
  bottom = std::clamp(std::round(bottom), 0.0, rows);
  if (right - left < 1.0 || bottom - top < 1.0) return std::nullopt;
  return tracking::Box{left, top, right - left, bottom - top};
}

void FrameView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(32, 32, 36));
  if (image_.isNull()) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                     message_.isEmpty() ? tr("No sequence open.\nFile ▸ Open, or drop a "
                                             "sequence folder here.")
                                        : message_);
    return;
  }
  painter.save();
  painter.translate(origin_);
  painter.scale(zoom_, zoom_);
  painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 1.0);
  painter.drawImage(QPointF(0, 0), image_);
  // The edit box first: the overlays (ground truth, trackers) stay visible
  // on top of the annotation they are compared with.
  DrawEditBox(painter, 0.0);
  DrawOverlays(painter, 0.0, 0);
  if (TwoPanes()) {
    DrawEditBox(painter, frame_->color.cols);
    DrawOverlays(painter, frame_->color.cols, 1);
  }
  painter.restore();
  if (mode_ != Mode::kColor && !compare_) DrawLegend(painter);
  DrawKey(painter, 0);
  if (compare_) DrawKey(painter, 1);
}

void FrameView::DrawKey(QPainter& painter, int pane) const {
  std::vector<const LegendEntry*> entries;
  for (const LegendEntry& e : legend_) {
    if (!compare_ || e.pane < 0 || e.pane == pane) entries.push_back(&e);
  }
  if (entries.empty()) return;
  const QFontMetrics metrics(painter.font());
  const int line = metrics.height() + 2;
  int text_width = 0;
  for (const LegendEntry* e : entries) {
    text_width = std::max(text_width, metrics.horizontalAdvance(e->text));
  }
  constexpr int kSample = 22;
  const QPointF pane_origin = origin_ + QPointF(pane * frame_->color.cols * zoom_, 0.0);
  const QSize key_size(kSample + text_width + 18, line * static_cast<int>(entries.size()) + 8);
  // Above the frame when the margin there has room, else left of it, else
  // in its top-left corner: the key should hide as little of the frame as
  // it can.
  QPoint at(std::max(4, static_cast<int>(pane_origin.x()) + 6),
            std::max(4, static_cast<int>(pane_origin.y()) + 6));
  if (pane_origin.y() >= key_size.height() + 8) {
    at.setY(static_cast<int>(pane_origin.y()) - key_size.height() - 4);
  } else if (pane == 0 && pane_origin.x() >= key_size.width() + 8) {
    at = QPoint(static_cast<int>(pane_origin.x()) - key_size.width() - 4,
                std::max(4, static_cast<int>(pane_origin.y())));
  }
  const QRect frame_rect(at, key_size);
  painter.save();
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0, 0, 0, 170));
  painter.drawRoundedRect(frame_rect, 4, 4);
  int y = at.y() + 4;
  for (const LegendEntry* e : entries) {
    QPen pen(e->color, 2.0);
    if (e->dashed) pen.setStyle(Qt::DashLine);
    painter.setPen(pen);
    painter.drawLine(at.x() + 6, y + line / 2, at.x() + 6 + kSample, y + line / 2);
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(QRect(at.x() + kSample + 12, y, text_width + 4, line),
                     Qt::AlignLeft | Qt::AlignVCenter, e->text);
    y += line;
  }
  painter.restore();
}

void FrameView::DrawOverlays(QPainter& painter, double x_offset, int pane) const {
  for (const BoxOverlay& overlay : overlays_) {
    if (compare_ && overlay.pane >= 0 && overlay.pane != pane) continue;
    QPen pen(overlay.color);
    pen.setCosmetic(true);
    pen.setWidthF(2.0);
    if (overlay.dashed) pen.setStyle(Qt::DashLine);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    const QRectF r(overlay.box.x + x_offset, overlay.box.y, overlay.box.w, overlay.box.h);
    painter.drawRect(r);
    if (!overlay.label.isEmpty()) {
      // Labels keep their screen size whatever the zoom.
      painter.save();
      painter.resetTransform();
      painter.setPen(overlay.color);
      painter.drawText(origin_ + r.topLeft() * zoom_ + QPointF(2, -4), overlay.label);
      painter.restore();
    }
  }
}

void FrameView::DrawEditBox(QPainter& painter, double x_offset) const {
  if (!edit_box_) return;
  const QColor color = edit_is_proposal_ && drag_ == Drag::kNone ? kProposalColor : kEditColor;
  QPen pen(color);
  pen.setCosmetic(true);
  pen.setWidthF(2.0);
  if (edit_is_proposal_ && drag_ == Drag::kNone) pen.setStyle(Qt::DashLine);
  painter.setPen(pen);
  painter.setBrush(Qt::NoBrush);
  const tracking::Box& b = *edit_box_;
  painter.drawRect(QRectF(b.x + x_offset, b.y, b.w, b.h));
  // Handles keep their screen size whatever the zoom.
  painter.save();
  painter.resetTransform();
  painter.setPen(QPen(Qt::black, 1.0));
  painter.setBrush(color);
  for (const auto& [at, edges] : Handles(b)) {
    const QPointF w = (at + QPointF(x_offset, 0)) * zoom_ + origin_;
    painter.drawRect(QRectF(w.x() - kHandleRadius + 1, w.y() - kHandleRadius + 1,
                            2 * kHandleRadius - 2, 2 * kHandleRadius - 2));
  }
  painter.restore();
}

void FrameView::DrawLegend(QPainter& painter) const {
  // A vertical bar of the depth colours with its range in mm.
  const int x = width() - kLegendWidth * 3 + 6;
  const int top = 20;
  const int bottom = height() - 20;
  if (bottom - top < 20) return;
  for (int y = top; y < bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - top) / (bottom - top);
    const int depth = static_cast<int>(depth_range_.min_mm +
                                       t * (depth_range_.max_mm - depth_range_.min_mm));
    const cv::Vec3b c = tracking::DepthColor(depth, depth_range_);
    painter.setPen(QColor(c[2], c[1], c[0]));
    painter.drawLine(x, y, x + kLegendWidth - 6, y);
  }
  painter.setPen(QColor(230, 230, 230));
  QFont font = painter.font();
  font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.8));
  painter.setFont(font);
  painter.drawText(QRect(x - 30, 2, kLegendWidth + 50, 16), Qt::AlignCenter,
                   QString("%1 mm").arg(depth_range_.max_mm));
  painter.drawText(QRect(x - 30, bottom + 2, kLegendWidth + 50, 16), Qt::AlignCenter,
                   QString("%1 mm").arg(depth_range_.min_mm));
}

void FrameView::resizeEvent(QResizeEvent* /*event*/) {
  if (fit_) ZoomToFit();
}

void FrameView::wheelEvent(QWheelEvent* event) {
  if (image_.isNull()) return;
  const double steps = event->angleDelta().y() / 120.0;
  const double new_zoom = std::clamp(zoom_ * std::pow(1.25, steps), kMinZoom, kMaxZoom);
  // Keep the content point under the cursor where it is.
  const QPointF cursor = event->position();
  const QPointF content = (cursor - origin_) / zoom_;
  zoom_ = new_zoom;
  origin_ = cursor - content * zoom_;
  fit_ = false;
  update();
  event->accept();
}

void FrameView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
    panning_ = true;
    pan_start_ = event->pos();
    setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  if (event->button() == Qt::LeftButton && editable_ && frame_ && !frame_->color.empty()) {
    const QPointF p = WidgetToImage(event->pos());
    const double tolerance = kHandleRadius / zoom_;
    drag_original_ = edit_box_;
    drag_start_ = p;
    drag_ = Drag::kDraw;
    if (edit_box_) {
      for (const auto& [at, edges] : Handles(*edit_box_)) {
        if (std::abs(p.x() - at.x()) <= tolerance && std::abs(p.y() - at.y()) <= tolerance) {
          drag_ = Drag::kResize;
          drag_edges_ = edges;
          break;
        }
      }
      const tracking::Box& b = *edit_box_;
      if (drag_ == Drag::kDraw && p.x() > b.x && p.x() < b.Right() && p.y() > b.y &&
          p.y() < b.Bottom()) {
        drag_ = Drag::kMove;
      }
    }
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void FrameView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    origin_ += event->pos() - pan_start_;
    pan_start_ = event->pos();
    fit_ = false;
    update();
  }
  if (!frame_ || frame_->color.empty()) return;
  const QPointF p = WidgetToImage(event->pos());
  if (drag_ != Drag::kNone) {
    UpdateDrag(p);
    if (edit_box_) emit boxDragged(*edit_box_);
  }
  const int col = static_cast<int>(std::floor(p.x()));
  const int row = static_cast<int>(std::floor(p.y()));
  const bool inside = col >= 0 && row >= 0 && col < frame_->color.cols && row < frame_->color.rows;
  int depth = 0;
  if (inside && !frame_->depth.empty()) depth = frame_->depth.at<uint16_t>(row, col);
  emit cursorMoved(p, depth, inside);
}

void FrameView::UpdateDrag(const QPointF& p) {
  if (!frame_ || frame_->color.empty()) return;
  const QPointF d = p - drag_start_;
  if (drag_ == Drag::kDraw) {
    edit_box_ = Normalized(drag_start_.x(), drag_start_.y(), p.x(), p.y());
  } else if (drag_original_) {
    const tracking::Box& o = *drag_original_;
    if (drag_ == Drag::kMove) {
      // Keeps its size: slides along the border instead of shrinking.
      const double x = std::clamp(std::round(o.x + d.x()), 0.0,
                                  std::max(0.0, frame_->color.cols - o.w));
      const double y = std::clamp(std::round(o.y + d.y()), 0.0,
                                  std::max(0.0, frame_->color.rows - o.h));
      edit_box_ = tracking::Box{x, y, o.w, o.h};
    } else {
      const auto moved = Normalized(o.x + (drag_edges_ & kLeft ? d.x() : 0.0),
                                    o.y + (drag_edges_ & kTop ? d.y() : 0.0),
                                    o.Right() + (drag_edges_ & kRight ? d.x() : 0.0),
                                    o.Bottom() + (drag_edges_ & kBottom ? d.y() : 0.0));
      if (moved) edit_box_ = moved;
    }
  }
  update();
}

void FrameView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    unsetCursor();
    event->accept();
    return;
  }
  if (drag_ != Drag::kNone && event->button() == Qt::LeftButton) {
    UpdateDrag(WidgetToImage(event->pos()));  // the release ends where it is
    drag_ = Drag::kNone;
    const std::optional<tracking::Box> edited = edit_box_;
    // The owner answers with SetEditBox; until then the view shows the old box.
    edit_box_ = drag_original_;
    update();
    if (edited && edited != drag_original_) emit boxEdited(*edited);
    event->accept();
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void FrameView::leaveEvent(QEvent* /*event*/) { emit cursorMoved(QPointF(), 0, false); }

}  // namespace rgbd::ui
