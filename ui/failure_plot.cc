#include "ui/failure_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ui/results_model.h"

namespace rgbd::ui {
namespace {

constexpr int kLabelWidth = 120;
constexpr int kRightMargin = 56;
constexpr int kHeaderHeight = 20;
constexpr int kOverlapHeight = 40;
constexpr int kErrorHeight = 26;
constexpr int kTrackerGap = 6;
constexpr int kTrackerHeight = kOverlapHeight + kErrorHeight + kTrackerGap;
constexpr int kBandAlpha = 170;

// Draws `values` (NaN: no value, a gap) over `rect`, v_max at the top and 0
// at the bottom, values clamped into [0, v_max]. With more values than
// pixels, each pixel column gets one vertical stroke over its values' range.
void DrawSeries(QPainter& painter, const std::vector<double>& values, int frames, QRectF rect,
                double v_max, const QColor& color) {
  if (frames <= 0 || values.empty()) return;
  const auto y_of = [&](double v) {
    return rect.bottom() - std::clamp(v, 0.0, v_max) / v_max * rect.height();
  };
  // A dark halo under the line keeps it visible over bands of any colour.
  const QPen halo(QColor(0, 0, 0, 200), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  const QPen line(color, 1.5);
  const int n = static_cast<int>(values.size());
  const double step = rect.width() / frames;
  if (step >= 1.0) {
    QPainterPath path;
    bool open = false;
    for (int i = 0; i < n; ++i) {
      if (std::isnan(values[i])) {
        open = false;
        continue;
      }
      const QPointF p(rect.left() + (i + 0.5) * step, y_of(values[i]));
      if (open) {
        path.lineTo(p);
      } else {
        path.moveTo(p);
        path.lineTo(p + QPointF(0.01, 0));  // a lone value still shows
        open = true;
      }
    }
    painter.setPen(halo);
    painter.drawPath(path);
    painter.setPen(line);
    painter.drawPath(path);
    return;
  }
  const int columns = static_cast<int>(std::ceil(rect.width()));
  std::vector<double> lo(columns, std::numeric_limits<double>::infinity());
  std::vector<double> hi(columns, -std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) {
    if (std::isnan(values[i])) continue;
    const int c = std::min(columns - 1, static_cast<int>(i * step));
    lo[c] = std::min(lo[c], values[i]);
    hi[c] = std::max(hi[c], values[i]);
  }
  for (const QPen& pen : {halo, line}) {
    painter.setPen(pen);
    for (int c = 0; c < columns; ++c) {
      if (lo[c] > hi[c]) continue;
      const double x = rect.left() + c + 0.5;
      painter.drawLine(QPointF(x, y_of(hi[c])), QPointF(x, y_of(lo[c]) + 0.5));
    }
  }
}

}  // namespace

FailurePlot::FailurePlot(const ResultsModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setObjectName("failurePlot");
  setMouseTracking(false);
  connect(model_, &ResultsModel::changed, this, [this] {
    updateGeometry();
    update();
  });
}

QSize FailurePlot::sizeHint() const {
  return {800, kHeaderHeight + std::max(1, model_->size()) * kTrackerHeight + 4};
}

QSize FailurePlot::minimumSizeHint() const {
  return {300, kHeaderHeight + std::max(1, model_->size()) * kTrackerHeight + 4};
}

void FailurePlot::SetLength(int frames) {
  length_ = std::max(0, frames);
  update();
}

void FailurePlot::SetCurrentFrame(int frame) {
  current_ = frame;
  update();
}

void FailurePlot::SetHighlighted(int index) {
  highlighted_ = index;
  update();
}

QRect FailurePlot::PlotRect() const {
  return QRect(kLabelWidth, kHeaderHeight, std::max(1, width() - kLabelWidth - kRightMargin),
               std::max(1, height() - kHeaderHeight));
}

int FailurePlot::FrameAt(int x) const {
  if (length_ <= 0) return -1;
  const QRect r = PlotRect();
  const int frame = static_cast<int>(std::floor((x - r.left()) * double(length_) / r.width()));
  return std::clamp(frame, 0, length_ - 1);
}

double FailurePlot::XOf(int frame) const {
  const QRect r = PlotRect();
  return r.left() + (frame + 0.5) * r.width() / std::max(1, length_);
}

QColor FailurePlot::TypeColor(tracking::FailureType type) {
  switch (type) {
    case tracking::FailureType::kTypeI:
      return QColor(255, 170, 0);
    case tracking::FailureType::kTypeII:
      return QColor(180, 90, 255);
    case tracking::FailureType::kTypeIII:
      return QColor(235, 50, 50);
    case tracking::FailureType::kNone:
      break;
  }
  return QColor(0, 0, 0, 0);
}

void FailurePlot::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(28, 28, 32));
  const QRect plot = PlotRect();
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
  painter.setFont(small);

  // Key of the bands.
  int x = 6;
  painter.setPen(QColor(200, 200, 200));
  const struct {
    tracking::FailureType type;
    const char* text;
  } kTypes[] = {{tracking::FailureType::kTypeI, "Type I: overlap below threshold"},
                {tracking::FailureType::kTypeII, "Type II: box, target absent"},
                {tracking::FailureType::kTypeIII, "Type III: target, no box"}};
  for (const auto& t : kTypes) {
    QColor swatch = TypeColor(t.type);
    swatch.setAlpha(kBandAlpha);  // as the bands show it
    painter.fillRect(QRect(x, 5, 12, 10), swatch);
    painter.setPen(QColor(200, 200, 200));
    const QString text = tr(t.text);
    painter.drawText(QPoint(x + 16, 14), text);
    x += 16 + painter.fontMetrics().horizontalAdvance(text) + 18;
  }
  if (model_->empty() || length_ <= 0) {
    painter.drawText(plot, Qt::AlignCenter,
                     tr("No results loaded: File ▸ Load Results… or Tracker ▸ Run Tracker…"));
    return;
  }

  // One scale for every tracker's centre error.
  double e_max = 10.0;
  for (int t = 0; t < model_->size(); ++t) {
    for (double e : model_->at(t).analysis.scores.center_errors) {
      if (std::isfinite(e)) e_max = std::max(e_max, e);
    }
  }
  const double frame_width = static_cast<double>(plot.width()) / length_;
  for (int t = 0; t < model_->size(); ++t) {
    const LoadedResults& entry = model_->at(t);
    const int top = plot.top() + t * kTrackerHeight;
    const QRectF overlap_rect(plot.left(), top, plot.width(), kOverlapHeight);
    const QRectF error_rect(plot.left(), top + kOverlapHeight, plot.width(), kErrorHeight - 2);
    painter.fillRect(overlap_rect, QColor(44, 44, 50));
    painter.fillRect(error_rect, QColor(38, 38, 44));
    for (const tracking::FailureSpan& span : entry.analysis.spans) {
      QColor band = TypeColor(span.type);
      band.setAlpha(kBandAlpha);
      const double x0 = plot.left() + span.first * frame_width;
      const double w = std::max(1.0, span.Length() * frame_width);
      painter.fillRect(QRectF(x0, overlap_rect.top(), w, overlap_rect.height()), band);
    }
    // The threshold r_t as a faint line.
    painter.setPen(QPen(QColor(255, 255, 255, 60), 1, Qt::DashLine));
    const double y_t = overlap_rect.bottom() - entry.analysis.options.threshold *
                                                   overlap_rect.height();
    painter.drawLine(QPointF(overlap_rect.left(), y_t), QPointF(overlap_rect.right(), y_t));
    // r_i = -1 (one box only) shows at 0: it fails every threshold.
    DrawSeries(painter, entry.analysis.scores.overlaps, length_, overlap_rect, 1.0,
               entry.color);
    DrawSeries(painter, entry.analysis.scores.center_errors, length_, error_rect, e_max,
               entry.color);

    QFont font = small;
    font.setBold(t == highlighted_);
    painter.setFont(font);
    painter.setPen(entry.visible ? entry.color : entry.color.darker(200));
    painter.drawText(QRectF(4, top, kLabelWidth - 8, kOverlapHeight / 2.0),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     painter.fontMetrics().elidedText(entry.name, Qt::ElideRight,
                                                      kLabelWidth - 8));
    painter.setFont(small);
    painter.setPen(QColor(170, 170, 170));
    painter.drawText(QRectF(4, top + kOverlapHeight / 2.0, kLabelWidth - 8,
                            kOverlapHeight / 2.0),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     tr("I %1 · II %2 · III %3")
                         .arg(entry.analysis.CountFrames(tracking::FailureType::kTypeI))
                         .arg(entry.analysis.CountFrames(tracking::FailureType::kTypeII))
                         .arg(entry.analysis.CountFrames(tracking::FailureType::kTypeIII)));
    painter.drawText(QRectF(4, error_rect.top(), kLabelWidth - 8, error_rect.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, tr("centre error"));
    painter.drawText(QRectF(overlap_rect.right() + 4, overlap_rect.top(), kRightMargin - 4, 14),
                     Qt::AlignLeft | Qt::AlignTop, tr("IoU 1"));
    painter.drawText(QRectF(overlap_rect.right() + 4, overlap_rect.bottom() - 14,
                            kRightMargin - 4, 14),
                     Qt::AlignLeft | Qt::AlignBottom, "0");
    painter.drawText(QRectF(error_rect.right() + 4, error_rect.top(), kRightMargin - 4, 14),
                     Qt::AlignLeft | Qt::AlignTop, tr("%1 px").arg(std::round(e_max)));
  }
  // The current frame.
  if (current_ >= 0 && current_ < length_) {
    painter.setPen(QPen(QColor(255, 255, 255), 1.0));
    const double xc = XOf(current_);
    painter.drawLine(QPointF(xc, plot.top()), QPointF(xc, plot.bottom()));
  }
}

void FailurePlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && length_ > 0 && event->pos().x() >= kLabelWidth) {
    emit frameClicked(FrameAt(event->pos().x()));
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void FailurePlot::mouseMoveEvent(QMouseEvent* event) {
  if ((event->buttons() & Qt::LeftButton) && length_ > 0) {
    emit frameClicked(FrameAt(event->pos().x()));
  }
}

}  // namespace rgbd::ui
