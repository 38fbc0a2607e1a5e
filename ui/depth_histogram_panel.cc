#include "ui/depth_histogram_panel.h"

#include <QPen>
#include <QVBoxLayout>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

namespace rgbd::ui {

using QtCharts::QAreaSeries;
using QtCharts::QChart;
using QtCharts::QChartView;
using QtCharts::QLineSeries;
using QtCharts::QValueAxis;
using annotation::DepthPanelData;
using annotation::kDepthPanelBinMm;

namespace {

QLineSeries* NewLine(const QString& name, const QColor& color, qreal width,
                     Qt::PenStyle style = Qt::SolidLine) {
  auto* series = new QLineSeries;
  series->setName(name);
  QPen pen(color);
  pen.setWidthF(width);
  pen.setStyle(style);
  series->setPen(pen);
  return series;
}

// A curve of (depth in mm, count) as chart points, the depth in metres.
QVector<QPointF> ToChart(const std::vector<std::pair<double, double>>& curve) {
  QVector<QPointF> points;
  points.reserve(static_cast<int>(curve.size()));
  for (const auto& [mm, count] : curve) points.append(QPointF(mm / 1000.0, count));
  return points;
}

}  // namespace

DepthHistogramPanel::DepthHistogramPanel(QWidget* parent)
    : QWidget(parent),
      view_(new QChartView(this)),
      chart_(new QChart),
      x_axis_(new QValueAxis),
      y_axis_(new QValueAxis),
      histogram_(new QAreaSeries),
      histogram_line_(new QLineSeries(histogram_)),
      target_(NewLine(tr("target"), QColor(0, 114, 178), 2.0)),
      occluder_(NewLine(tr("occluder"), QColor(213, 94, 0), 2.0)),
      threshold_(NewLine(tr("μ − σ"), QColor(60, 60, 60), 1.5, Qt::DashLine)) {
  setObjectName("depthHistogramPanel");
  setMinimumSize(260, 200);
  chart_->setAnimationOptions(QChart::NoAnimation);
  chart_->setBackgroundBrush(Qt::white);
  chart_->setMargins(QMargins(4, 4, 4, 4));
  chart_->legend()->setAlignment(Qt::AlignBottom);
  QFont title = chart_->titleFont();
  title.setPointSizeF(std::max(8.0, title.pointSizeF()));
  title.setBold(false);
  chart_->setTitleFont(title);

  histogram_->setName(tr("depths"));
  histogram_->setUpperSeries(histogram_line_);
  histogram_->setColor(QColor(150, 150, 150, 150));
  histogram_->setBorderColor(QColor(110, 110, 110));

  x_axis_->setTitleText(tr("depth (m)"));
  x_axis_->setLabelFormat("%.2f");
  x_axis_->setTickCount(5);
  y_axis_->setTitleText(tr("pixels per %1 mm").arg(kDepthPanelBinMm, 0, 'f', 0));
  y_axis_->setLabelFormat("%d");
  y_axis_->setTickCount(5);
  chart_->addAxis(x_axis_, Qt::AlignBottom);
  chart_->addAxis(y_axis_, Qt::AlignLeft);
  for (QtCharts::QAbstractSeries* series :
       std::initializer_list<QtCharts::QAbstractSeries*>{histogram_, target_, occluder_,
                                                         threshold_}) {
    chart_->addSeries(series);
    series->attachAxis(x_axis_);
    series->attachAxis(y_axis_);
  }

  view_->setChart(chart_);  // the view owns the chart, the chart its series and axes
  view_->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  Recompute();
}

void DepthHistogramPanel::SetInput(std::shared_ptr<const tracking::RgbdFrame> frame,
                                   std::optional<tracking::Box> box) {
  frame_ = std::move(frame);
  box_ = box;
  Update();
}

void DepthHistogramPanel::SetBox(std::optional<tracking::Box> box) {
  if (box == box_ && !stale_) return;
  box_ = box;
  Update();
}

void DepthHistogramPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) Recompute();
}

void DepthHistogramPanel::Update() {
  stale_ = true;
  if (isVisible()) Recompute();
}

QString DepthHistogramPanel::summary() const { return chart_->title(); }

void DepthHistogramPanel::Recompute() {
  stale_ = false;
  data_ = frame_ ? annotation::ComputeDepthPanelData(frame_->depth, box_) : DepthPanelData{};
  const bool show = data_.HasDepth();
  for (QtCharts::QAbstractSeries* series :
       std::initializer_list<QtCharts::QAbstractSeries*>{histogram_, target_, threshold_}) {
    series->setVisible(show);
  }
  occluder_->setVisible(show && data_.occluder.IsValid());
  x_axis_->setVisible(show);
  y_axis_->setVisible(show);
  if (!show) {
    chart_->setTitle(!frame_ ? tr("No frame")
                     : !data_.has_box ? tr("No box on this frame")
                                      : tr("No depth in the box"));
    histogram_line_->clear();
    target_->clear();
    occluder_->clear();
    threshold_->clear();
    return;
  }

  const tracking::DepthHistogram& h = data_.histogram;
  const double first = h.first_mm;
  const double last = h.first_mm + h.bin_mm * static_cast<double>(h.counts.size());
  QVector<QPointF> steps;
  steps.reserve(static_cast<int>(h.counts.size()) * 2 + 2);
  steps.append(QPointF(first / 1000.0, 0.0));
  double peak = 0.0;
  for (size_t i = 0; i < h.counts.size(); ++i) {
    const double lo = (first + h.bin_mm * static_cast<double>(i)) / 1000.0;
    const double c = h.counts[i];
    steps.append(QPointF(lo, c));
    steps.append(QPointF(lo + h.bin_mm / 1000.0, c));
    peak = std::max(peak, c);
  }
  steps.append(QPointF(last / 1000.0, 0.0));
  histogram_line_->replace(steps);

  const auto [lo, hi] = data_.RangeMm();
  const QVector<QPointF> target = ToChart(data_.Curve(data_.target, lo, hi));
  const QVector<QPointF> occluder = ToChart(data_.Curve(data_.occluder, lo, hi));
  for (const QVector<QPointF>* curve : {&target, &occluder}) {
    for (const QPointF& p : *curve) peak = std::max(peak, p.y());
  }
  const double top = std::max(1.0, std::ceil(peak * 1.1));
  target_->replace(target);
  occluder_->replace(occluder);
  // Round ticks (0.5 m, 100 pixels) rather than the data's odd limits.
  x_axis_->setTickCount(5);
  x_axis_->setRange(lo / 1000.0, hi / 1000.0);
  x_axis_->applyNiceNumbers();
  y_axis_->setTickCount(5);
  y_axis_->setRange(0.0, top);
  y_axis_->applyNiceNumbers();
  const double threshold = (data_.target.mean_mm - data_.target.sigma_mm) / 1000.0;
  threshold_->replace(
      QVector<QPointF>{QPointF(threshold, 0.0), QPointF(threshold, y_axis_->max())});

  QString title = tr("O<sub>i</sub> %1 · μ %2 mm · σ %3 mm")
                      .arg(data_.occlusion, 0, 'f', 2)
                      .arg(data_.target.mean_mm, 0, 'f', 0)
                      .arg(data_.target.sigma_mm, 0, 'f', 0);
  if (data_.occluder.IsValid()) {
    title += tr("<br>occluder μ %1 mm · σ %2 mm")
                 .arg(data_.occluder.mean_mm, 0, 'f', 0)
                 .arg(data_.occluder.sigma_mm, 0, 'f', 0);
  }
  chart_->setTitle(title);
}

}  // namespace rgbd::ui
