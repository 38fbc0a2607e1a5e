#include "ui/timeline_strip.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

#include "ui/annotation_controller.h"

namespace rgbd::ui {
namespace {

using annotation::TimelineState;

// Rows, top to bottom (pixels).
constexpr int kMarginX = 8;
constexpr int kSparkTop = 6;
constexpr int kSparkHeight = 22;
constexpr int kMarkHeight = 6;  // keyframe marks above the band, flags below
constexpr int kBandHeight = 16;
constexpr int kLegendHeight = 16;
constexpr int kBandTop = kSparkTop + kSparkHeight + kMarkHeight;
constexpr int kLegendTop = kBandTop + kBandHeight + kMarkHeight + 3;
constexpr int kHeight = kLegendTop + kLegendHeight + 2;

const QColor kKeyframeColor(35, 40, 48);
const QColor kFlagColor(222, 52, 52);
const QColor kSparkColor(40, 110, 200);
const QColor kSparkBackground(238, 241, 245);

// Triangle of width 2 * half pointing down (tip at y + h) or up (tip at y).
QPainterPath Triangle(double cx, double y, double half, double h, bool down) {
  QPainterPath path;
  if (down) {
    path.moveTo(cx - half, y);
    path.lineTo(cx + half, y);
    path.lineTo(cx, y + h);
  } else {
    path.moveTo(cx - half, y + h);
    path.lineTo(cx + half, y + h);
    path.lineTo(cx, y);
  }
  path.closeSubpath();
  return path;
}

}  // namespace

TimelineStrip::TimelineStrip(QWidget* parent) : QWidget(parent) {
  setObjectName("timelineStrip");
  setMouseTracking(false);
  // Clicks must not take the keys away from the frame view.
  setFocusPolicy(Qt::NoFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

QColor TimelineStrip::ColorOf(TimelineState state) {
  switch (state) {
    case TimelineState::kUnreviewed:
      return QColor(196, 200, 206);
    case TimelineState::kProposed:
      return QColor(245, 158, 40);
    case TimelineState::kInterpolated:
      return QColor(240, 214, 96);
    case TimelineState::kConfirmed:
      return QColor(52, 168, 83);
    case TimelineState::kPartlyOccluded:
      return QColor(30, 130, 140);
    case TimelineState::kOccluded:
      return QColor(132, 84, 196);
    case TimelineState::kAbsent:
      return QColor(62, 72, 90);
  }
  return Qt::black;
}

QSize TimelineStrip::sizeHint() const { return {600, kHeight}; }
QSize TimelineStrip::minimumSizeHint() const { return {120, kHeight}; }

void TimelineStrip::Invalidate() {
  columns_valid_ = false;
  update();
}

void TimelineStrip::SetTrack(const annotation::AnnotationTrack& track) {
  frames_ = annotation::TimelineFrames(track);
  Invalidate();
}

void TimelineStrip::UpdateFrames(const annotation::AnnotationTrack& track, int first, int last) {
  if (track.Length() != length()) {
    SetTrack(track);
    return;
  }
  first = std::max(first, 0);
  last = std::min(last, length() - 1);
  for (int i = first; i <= last; ++i) {
    frames_[static_cast<size_t>(i)] = annotation::TimelineFrameOf(track.At(i));
  }
  Invalidate();
}

void TimelineStrip::SetLength(int length) {
  frames_.assign(static_cast<size_t>(std::max(length, 0)), annotation::TimelineFrame{});
  if (current_ >= length) current_ = -1;
  Invalidate();
}

void TimelineStrip::SetCurrent(int frame) {
  if (frame == current_) return;
  current_ = frame;
  update();
}

void TimelineStrip::SetFlagged(std::set<int> flagged) {
  flagged_ = std::move(flagged);
  Invalidate();
}

QRect TimelineStrip::Track() const {
  return QRect(kMarginX, 0, std::max(1, width() - 2 * kMarginX), height());
}

QRect TimelineStrip::StateBand() const {
  const QRect track = Track();
  return QRect(track.left(), kBandTop, track.width(), kBandHeight);
}

QRect TimelineStrip::SparklineBand() const {
  const QRect track = Track();
  return QRect(track.left(), kSparkTop, track.width(), kSparkHeight);
}

int TimelineStrip::FrameAt(int x) const {
  if (frames_.empty()) return -1;
  const QRect track = Track();
  const std::int64_t n = length();
  const std::int64_t frame = (static_cast<std::int64_t>(x) - track.left()) * n / track.width();
  return static_cast<int>(std::clamp<std::int64_t>(frame, 0, n - 1));
}

int TimelineStrip::XOf(int frame) const {
  const QRect track = Track();
  if (frames_.empty()) return track.left();
  return track.left() + static_cast<int>((frame + 0.5) * track.width() / length());
}

std::pair<int, int> TimelineStrip::ColumnSpan(int c, int count) const {
  const QRect track = Track();
  const std::int64_t w = track.width();
  return {track.left() + static_cast<int>(c * w / count),
          track.left() + static_cast<int>((c + 1) * w / count)};
}

const std::vector<annotation::TimelineColumn>& TimelineStrip::Columns() const {
  if (!columns_valid_) {
    columns_ = frames_.empty() ? std::vector<annotation::TimelineColumn>{}
                               : annotation::SummarizeTimeline(frames_, flagged_, Track().width());
    columns_valid_ = true;
  }
  return columns_;
}

void TimelineStrip::resizeEvent(QResizeEvent* event) {
  columns_valid_ = false;
  QWidget::resizeEvent(event);
}

void TimelineStrip::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QRect band = StateBand();
  const QRect spark = SparklineBand();
  painter.fillRect(spark, kSparkBackground);
  if (frames_.empty()) {
    painter.fillRect(band, ColorOf(TimelineState::kUnreviewed).lighter(115));
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawText(band, Qt::AlignCenter, tr("no sequence"));
    DrawLegend(painter);
    return;
  }
  const auto& columns = Columns();
  const int count = static_cast<int>(columns.size());

  // States: one rectangle per run of equal columns.
  for (int c = 0; c < count;) {
    int end = c + 1;
    while (end < count && columns[end].state == columns[c].state) ++end;
    const int x0 = ColumnSpan(c, count).first;
    const int x1 = ColumnSpan(end - 1, count).second;
    painter.fillRect(QRect(x0, band.top(), std::max(1, x1 - x0), band.height()),
                     ColorOf(columns[c].state));
    c = end;
  }
  // Frame boundaries when frames are wide enough to tell apart.
  if (band.width() / count >= 10) {
    painter.setPen(QColor(255, 255, 255, 90));
    for (int c = 1; c < count; ++c) {
      const int x = ColumnSpan(c, count).first;
      painter.drawLine(x, band.top(), x, band.bottom());
    }
  }
  painter.setPen(QColor(0, 0, 0, 60));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(band.adjusted(0, 0, -1, -1));

  painter.setRenderHint(QPainter::Antialiasing);
  // Confidence sparkline: the threshold under which Track Forward stops, then
  // the lowest confidence of each column, broken where there is none.
  const auto y_of = [&spark](double confidence) {
    return spark.bottom() - std::clamp(confidence, 0.0, 1.0) * (spark.height() - 2);
  };
  painter.setPen(QPen(QColor(150, 156, 165), 1, Qt::DotLine));
  painter.drawLine(QPointF(spark.left(), y_of(kMinTrackConfidence)),
                   QPointF(spark.right(), y_of(kMinTrackConfidence)));
  QPainterPath line;
  QPainterPath area;
  bool open = false;
  double run_start = 0;
  double last_x = 0;
  const auto close_run = [&] {
    if (!open) return;
    area.lineTo(last_x, spark.bottom() + 1);
    area.lineTo(run_start, spark.bottom() + 1);
    area.closeSubpath();
    open = false;
  };
  for (int c = 0; c < count; ++c) {
    const auto [x0, x1] = ColumnSpan(c, count);
    if (std::isnan(columns[c].confidence)) {
      close_run();
      continue;
    }
    const double x = 0.5 * (x0 + x1);
    const double y = y_of(columns[c].confidence);
    if (!open) {
      line.moveTo(x, y);
      area.moveTo(x, spark.bottom() + 1);
      area.lineTo(x, y);
      run_start = x;
      open = true;
    } else {
      line.lineTo(x, y);
      area.lineTo(x, y);
    }
    last_x = x;
  }
  close_run();
  QColor fill = kSparkColor;
  fill.setAlpha(80);
  painter.fillPath(area, fill);
  painter.setPen(QPen(kSparkColor, 1.5));
  painter.drawPath(line);

  // Keyframe marks above the band, flags below.
  painter.setPen(Qt::NoPen);
  for (int c = 0; c < count; ++c) {
    if (!columns[c].keyframe && !columns[c].flagged) continue;
    const auto [x0, x1] = ColumnSpan(c, count);
    const double cx = 0.5 * (x0 + x1);
    if (columns[c].keyframe) {
      painter.setBrush(kKeyframeColor);
      painter.drawPath(Triangle(cx, band.top() - kMarkHeight, 3.5, kMarkHeight - 0.5, true));
    }
    if (columns[c].flagged) {
      painter.setBrush(kFlagColor);
      painter.drawPath(Triangle(cx, band.bottom() + 1.5, 3.5, kMarkHeight - 0.5, false));
    }
  }

  // The current frame: a dark line with a light halo, readable on any state.
  if (current_ >= 0 && current_ < length()) {
    const int x = XOf(current_);
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.fillRect(QRect(x - 2, spark.top(), 5, band.bottom() - spark.top() + 1),
                     QColor(255, 255, 255, 200));
    painter.fillRect(QRect(x - 1, spark.top(), 3, band.bottom() - spark.top() + 1),
                     QColor(20, 20, 24));
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(QColor(20, 20, 24));
    painter.drawPath(Triangle(x + 0.5, spark.top() - 3, 5, 6, true));
  }
  painter.setRenderHint(QPainter::Antialiasing, false);
  DrawLegend(painter);
}

void TimelineStrip::DrawLegend(QPainter& painter) const {
  QFont font = painter.font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const int mid = kLegendTop + kLegendHeight / 2;
  int x = Track().left();
  const int right = Track().right();
  const auto item = [&](const QString& text, const std::function<void(int)>& swatch) {
    const int w = 14 + metrics.horizontalAdvance(text) + 10;
    if (x + w > right) return false;
    swatch(x);
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(x + 14, kLegendTop, w, kLegendHeight), Qt::AlignVCenter, text);
    x += w;
    return true;
  };
  for (const TimelineState state : annotation::AllTimelineStates()) {
    const bool shown = item(annotation::ToString(state), [&](int x0) {
      painter.fillRect(QRect(x0, mid - 5, 10, 10), ColorOf(state));
      painter.setPen(QColor(0, 0, 0, 60));
      painter.setBrush(Qt::NoBrush);
      painter.drawRect(QRect(x0, mid - 5, 9, 9));
    });
    if (!shown) return;
  }
  painter.setRenderHint(QPainter::Antialiasing);
  const bool shown = item(tr("keyframe"), [&](int x0) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(kKeyframeColor);
    painter.drawPath(Triangle(x0 + 5, mid - 3, 4, 6, true));
  }) && item(tr("flagged"), [&](int x0) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(kFlagColor);
    painter.drawPath(Triangle(x0 + 5, mid - 3, 4, 6, false));
  }) && item(tr("confidence"), [&](int x0) {
    painter.setPen(QPen(kSparkColor, 1.5));
    painter.drawLine(QPointF(x0, mid + 3), QPointF(x0 + 4, mid - 3));
    painter.drawLine(QPointF(x0 + 4, mid - 3), QPointF(x0 + 10, mid + 1));
  });
  (void)shown;
  painter.setRenderHint(QPainter::Antialiasing, false);
}

QString TimelineStrip::ToolTipAt(int x) const {
  if (frames_.empty()) return {};
  const auto& columns = Columns();
  const int frame = FrameAt(x);
  // The column holding `frame`.
  const auto it = std::upper_bound(columns.begin(), columns.end(), frame,
                                   [](int f, const auto& column) { return f < column.first; });
  const annotation::TimelineColumn& column = *(it - 1);
  QString text = column.first == column.last
                     ? tr("Frame %1: %2").arg(column.first + 1)
                     : tr("Frames %1–%2: %3").arg(column.first + 1).arg(column.last + 1);
  text = text.arg(annotation::ToString(column.state));
  if (!std::isnan(column.confidence)) {
    text += column.first == column.last ? tr(" · confidence %1") : tr(" · lowest confidence %1");
    text = text.arg(column.confidence, 0, 'f', 2);
  }
  if (column.keyframe) text += tr(" · keyframe");
  if (column.flagged) text += tr(" · flagged");
  return text + tr("\nClick or drag to go there.");
}

bool TimelineStrip::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString text = help->pos().y() < kLegendTop
                             ? ToolTipAt(help->pos().x())
                             : tr("Frame states, keyframes (marks above), flagged frames (marks "
                                  "below) and the tracker's confidence (the line above; dotted: "
                                  "where Track Forward stops).");
    if (text.isEmpty()) {
      QToolTip::hideText();
    } else {
      QToolTip::showText(help->globalPos(), text, this);
    }
    return true;
  }
  return QWidget::event(event);
}

void TimelineStrip::RequestFrameAt(int x) {
  const int frame = FrameAt(x);
  if (frame < 0 || frame == last_requested_) return;
  last_requested_ = frame;
  emit frameRequested(frame);
}

void TimelineStrip::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || event->pos().y() >= kLegendTop) {
    QWidget::mousePressEvent(event);
    return;
  }
  dragging_ = true;
  last_requested_ = -1;
  RequestFrameAt(event->pos().x());
}

void TimelineStrip::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_ && (event->buttons() & Qt::LeftButton)) RequestFrameAt(event->pos().x());
}

void TimelineStrip::mouseReleaseEvent(QMouseEvent* event) {
  if (dragging_ && event->button() == Qt::LeftButton) {
    RequestFrameAt(event->pos().x());
    dragging_ = false;
  }
}

}  // namespace rgbd::ui
