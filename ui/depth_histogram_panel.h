#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include <opencv2/core.hpp>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/trackers/depth_model.h"

namespace QtCharts {
class QAreaSeries;
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace rgbd::ui {

// What the depth panel shows for one box, computed with the tracker's own
// depth model (tracking/trackers/depth_model.h); no Qt, so tests need no widgets.
struct DepthPanelData {
  bool has_box = false;
  tracking::DepthHistogram histogram;  // empty counts: no depth in the box
  tracking::DepthGaussian target;      // FitTargetDepth
  tracking::DepthGaussian occluder;    // FitOccluderDepth; invalid when none
  double occlusion = 0.0;              // O_i of the target

  bool HasDepth() const { return histogram.valid > 0 && target.IsValid(); }
  // A Gaussian's density scaled to the histogram: the expected count of a
  // bin centred at `depth_mm` for the pixels the Gaussian holds.
  double ExpectedCount(const tracking::DepthGaussian& g, double depth_mm) const;
};

constexpr double kDepthPanelBinMm = 50.0;
// At most this many pixels of the box are read: keeps dragging smooth.
constexpr int kDepthPanelMaxSamples = 20000;

DepthPanelData ComputeDepthPanelData(const cv::Mat& depth,
                                     const std::optional<tracking::Box>& box,
                                     int max_samples = kDepthPanelMaxSamples);

// A chart of the depths in the current box: their histogram (50 mm bins),
// the target's fitted Gaussian, the occluder's when there is one, the
// occlusion threshold mu - sigma, and O_i, mu and sigma in the title.
class DepthHistogramPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DepthHistogramPanel(QWidget* parent = nullptr);

  // The frame and its box (none: nothing to show).
  void SetInput(std::shared_ptr<const tracking::RgbdFrame> frame,
                std::optional<tracking::Box> box);
  // A new box on the same frame, e.g. while it is dragged.
  void SetBox(std::optional<tracking::Box> box);

  const DepthPanelData& data() const { return data_; }
  const std::optional<tracking::Box>& box() const { return box_; }
  QtCharts::QChart* chart() const { return chart_; }
  // The text shown above the chart (the statistics or why there are none).
  QString summary() const;

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  // Recomputes now when visible, else on the next show.
  void Update();
  void Recompute();

  std::shared_ptr<const tracking::RgbdFrame> frame_;
  std::optional<tracking::Box> box_;
  DepthPanelData data_;
  bool stale_ = true;

  QtCharts::QChartView* view_;
  QtCharts::QChart* chart_;
  QtCharts::QValueAxis* x_axis_;
  QtCharts::QValueAxis* y_axis_;
  QtCharts::QAreaSeries* histogram_;
  QtCharts::QLineSeries* histogram_line_;
  QtCharts::QLineSeries* target_;
  QtCharts::QLineSeries* occluder_;
  QtCharts::QLineSeries* threshold_;
};

}  // namespace rgbd::ui
