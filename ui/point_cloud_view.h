#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/trackers/depth_model.h"
#include "tracking/trackers/point_cloud.h"

class QCheckBox;
class QLabel;
class QSpinBox;

namespace rgbd::ui {

// Sets the default OpenGL surface format that the 3D view's VTK widget
// needs; call it before the QApplication exists (VTK's requirement).
void SetDefaultSurfaceFormatFor3d();

// The current frame in 3D (a QVTKOpenGLNativeWidget; VTK stays in the .cc):
// its depth back-projected with the camera's intrinsics and coloured by the
// colour image, the box's target points tinted green and its occluder
// points (O_i's pixels) orange, the box's viewing frustum as lines. Drag to
// orbit, wheel to zoom, shift-drag (or middle-drag) to pan. Like the depth
// panel, it recomputes only while visible.
class PointCloudView : public QWidget {
  Q_OBJECT

 public:
  explicit PointCloudView(QWidget* parent = nullptr);
  ~PointCloudView() override;

  // The frame (its own intrinsics) and its box; none: no box to label.
  void SetInput(std::shared_ptr<const tracking::RgbdFrame> frame,
                std::optional<tracking::Box> box);
  // A new box on the same frame, e.g. while it is dragged.
  void SetBox(std::optional<tracking::Box> box);

  // Back to the sensor's viewpoint: at the origin, y down, the colour
  // camera's field of view, looking at the target's points (the orbit's
  // centre), or down +z at the cloud's median depth when there is no target.
  void ResetView();
  // Orbits the camera about its focal point (degrees), as a drag would.
  void Orbit(double azimuth_deg, double elevation_deg);
  void SetPointSize(int pixels);
  // False: the points keep their image colours, no tint.
  void SetHighlight(bool on);

  // Renders now (a no-op while hidden) and returns the widget's framebuffer.
  QImage RenderToImage();

  const tracking::PointCloud& cloud() const { return cloud_; }
  const tracking::DepthGaussian& target() const { return target_; }
  const tracking::DepthGaussian& occluder() const { return occluder_; }
  int pointCount() const { return cloud_.Size(); }
  int targetCount() const { return cloud_.Count(tracking::PointLabel::kTarget); }
  int occluderCount() const { return cloud_.Count(tracking::PointLabel::kOccluder); }
  // Milliseconds the last recompute took: the cloud, then its VTK data.
  double lastBuildMs() const { return build_ms_; }
  double lastUploadMs() const { return upload_ms_; }
  // The text under the view (the counts, or why there is nothing).
  QString status() const;

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  struct Vtk;

  // The VTK widget is made on the first show: a QOpenGLWidget switches its
  // whole window to OpenGL composition, which a window that never shows the
  // 3D view should not pay for (and Qt's offscreen platform cannot do).
  void EnsureVtk();
  void Update();
  void Recompute();
  void Upload();
  void RenderIfVisible();

  std::unique_ptr<Vtk> vtk_;  // null until first shown
  QWidget* canvas_;           // holds the VTK widget
  std::shared_ptr<const tracking::RgbdFrame> frame_;
  std::optional<tracking::Box> box_;
  tracking::PointCloud cloud_;
  tracking::DepthGaussian target_;
  tracking::DepthGaussian occluder_;
  tracking::PointCloudOptions options_;
  bool stale_ = true;
  bool highlight_ = true;
  bool camera_placed_ = false;
  tracking::Intrinsics placed_for_;  // the camera of the last Reset view
  double build_ms_ = 0.0;
  double upload_ms_ = 0.0;

  QLabel* status_;
  QSpinBox* point_size_;
  QCheckBox* highlight_box_;
};

}  // namespace rgbd::ui
