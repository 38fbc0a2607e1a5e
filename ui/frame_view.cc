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
  cv::Mat depth_bgr = frame_->depth.empty()
                          ? cv::Mat(color.size(), CV_8UC3, cv::Scalar::all(0))
                          : tracking::ColorizeDepth(frame_->depth, depth_range_);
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
      cv::hconcat(color, depth_bgr, shown);
      break;
  }
  image_ = BgrToQImage(shown);
}

QSize FrameView::ContentSize() const {
  if (!frame_ || frame_->color.empty()) return {};
  const int width = frame_->color.cols * (mode_ == Mode::kSideBySide ? 2 : 1);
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
  if (mode_ == Mode::kSideBySide && frame_ && p.x() >= frame_->color.cols) {
    p.setX(p.x() - frame_->color.cols);
  }
  return p;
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
  DrawOverlays(painter, 0.0);
  if (mode_ == Mode::kSideBySide) DrawOverlays(painter, frame_->color.cols);
  painter.restore();
  if (mode_ != Mode::kColor) DrawLegend(painter);
}

void FrameView::DrawOverlays(QPainter& painter, double x_offset) const {
  for (const BoxOverlay& overlay : overlays_) {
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
  const int col = static_cast<int>(std::floor(p.x()));
  const int row = static_cast<int>(std::floor(p.y()));
  const bool inside = col >= 0 && row >= 0 && col < frame_->color.cols && row < frame_->color.rows;
  int depth = 0;
  if (inside && !frame_->depth.empty()) depth = frame_->depth.at<uint16_t>(row, col);
  emit cursorMoved(p, depth, inside);
}

void FrameView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    unsetCursor();
    event->accept();
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void FrameView::leaveEvent(QEvent* /*event*/) { emit cursorMoved(QPointF(), 0, false); }

}  // namespace rgbd::ui
