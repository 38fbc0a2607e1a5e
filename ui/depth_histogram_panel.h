#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include "annotation/depth_panel_data.h"
#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"

namespace QtCharts {
class QAreaSeries;
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace rgbd::ui {

// A chart of the depths in the current box: their histogram (50 mm bins),
// the target's fitted Gaussian, the occluder's when there is one, the
// occlusion threshold mu - sigma, and O_i, mu and sigma in the title. It
// draws annotation::ComputeDepthPanelData's result.
class DepthHistogramPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DepthHistogramPanel(QWidget* parent = nullptr);

  // The frame and its box (none: nothing to show).
  void SetInput(std::shared_ptr<const tracking::RgbdFrame> frame,
                std::optional<tracking::Box> box);
  // A new box on the same frame, e.g. while it is dragged.
  void SetBox(std::optional<tracking::Box> box);

  const annotation::DepthPanelData& data() const { return data_; }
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
  annotation::DepthPanelData data_;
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
