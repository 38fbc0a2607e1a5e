#include "ui/point_cloud_view.h"

#include <QCheckBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "annotation/depth_panel_data.h"

namespace rgbd::ui {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBackground[3] = {0.08, 0.08, 0.10};
// The frustum runs from just in front of the sensor to a little behind the
// target (or kFarWithoutTarget metres).
constexpr double kFrustumNearM = 0.1;
constexpr double kFarWithoutTarget = 4.0;

}  // namespace

void SetDefaultSurfaceFormatFor3d() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

// The VTK side: one renderer holding the cloud (vertices with per-point
// RGB) and the frustum (lines).
struct PointCloudView::Vtk {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPolyDataMapper> cloud_mapper;
  vtkNew<vtkActor> cloud_actor;
  vtkNew<vtkPolyData> frustum;
  vtkNew<vtkPolyDataMapper> frustum_mapper;
  vtkNew<vtkActor> frustum_actor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
};

PointCloudView::PointCloudView(QWidget* parent)
    : QWidget(parent),
      canvas_(new QWidget(this)),
      status_(new QLabel(this)),
      point_size_(new QSpinBox(this)),
      highlight_box_(new QCheckBox(tr("Highlight"), this)) {
  setObjectName("pointCloudView");
  setMinimumSize(260, 220);
  auto* canvas_layout = new QVBoxLayout(canvas_);
  canvas_layout->setContentsMargins(0, 0, 0, 0);

  auto* reset = new QPushButton(tr("Reset view"), this);
  reset->setObjectName("resetViewButton");
  reset->setToolTip(tr("Back to the sensor's viewpoint"));
  point_size_->setObjectName("pointSizeSpin");
  point_size_->setRange(1, 10);
  point_size_->setValue(2);
  point_size_->setPrefix(tr("point "));
  point_size_->setSuffix(tr(" px"));
  highlight_box_->setObjectName("highlightCheck");
  highlight_box_->setChecked(true);
  highlight_box_->setToolTip(tr("Tint the target's points green and the occluder's orange"));
  status_->setObjectName("pointCloudStatus");
  status_->setWordWrap(true);

  auto* controls = new QHBoxLayout;
  controls->setContentsMargins(4, 2, 4, 2);
  controls->addWidget(reset);
  controls->addWidget(point_size_);
  controls->addWidget(highlight_box_);
  controls->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(canvas_, 1);
  layout->addLayout(controls);
  layout->addWidget(status_);

  connect(reset, &QPushButton::clicked, this, &PointCloudView::ResetView);
  connect(point_size_, qOverload<int>(&QSpinBox::valueChanged), this,
          &PointCloudView::SetPointSize);
  connect(highlight_box_, &QCheckBox::toggled, this, &PointCloudView::SetHighlight);
  Recompute();
}

PointCloudView::~PointCloudView() = default;

void PointCloudView::EnsureVtk() {
  if (vtk_) return;
  vtk_ = std::make_unique<Vtk>();
  Vtk& v = *vtk_;
  v.widget = new QVTKOpenGLNativeWidget(canvas_);
  v.widget->setObjectName("pointCloudVtkWidget");
  v.widget->setRenderWindow(v.window);
  v.window->AddRenderer(v.renderer);
  v.renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  v.window->GetInteractor()->SetInteractorStyle(v.style);

  v.cloud_mapper->SetInputData(v.cloud);
  v.cloud_mapper->SetColorModeToDirectScalars();
  v.cloud_mapper->SetScalarModeToUsePointData();
  v.cloud_mapper->ScalarVisibilityOn();
  v.cloud_actor->SetMapper(v.cloud_mapper);
  v.cloud_actor->GetProperty()->SetLighting(false);  // points have no normals
  v.cloud_actor->GetProperty()->SetPointSize(static_cast<float>(point_size_->value()));
  v.renderer->AddActor(v.cloud_actor);

  v.frustum_mapper->SetInputData(v.frustum);
  v.frustum_mapper->ScalarVisibilityOff();
  v.frustum_actor->SetMapper(v.frustum_mapper);
  v.frustum_actor->GetProperty()->SetLighting(false);
  v.frustum_actor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  v.frustum_actor->GetProperty()->SetLineWidth(2.0f);
  v.frustum_actor->VisibilityOff();
  v.renderer->AddActor(v.frustum_actor);

  canvas_->layout()->addWidget(v.widget);
  canvas_->layout()->activate();  // its size now: Reset view reads it
  v.widget->show();
}

void PointCloudView::SetInput(std::shared_ptr<const tracking::RgbdFrame> frame,
                              std::optional<tracking::Box> box) {
  frame_ = std::move(frame);
  box_ = box;
  Update();
}

void PointCloudView::SetBox(std::optional<tracking::Box> box) {
  if (box == box_ && !stale_) return;
  box_ = box;
  Update();
}

void PointCloudView::SetPointSize(int pixels) {
  if (point_size_->value() != pixels) {
    point_size_->setValue(pixels);  // comes back here through valueChanged
    return;
  }
  if (!vtk_) return;  // applied when it is made
  vtk_->cloud_actor->GetProperty()->SetPointSize(static_cast<float>(pixels));
  RenderIfVisible();
}

void PointCloudView::SetHighlight(bool on) {
  if (highlight_box_->isChecked() != on) {
    highlight_box_->setChecked(on);
    return;
  }
  highlight_ = on;
  Upload();
  RenderIfVisible();
}

void PointCloudView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  const bool first = !vtk_;
  EnsureVtk();
  if (stale_ || first) Recompute();
}

void PointCloudView::Update() {
  stale_ = true;
  if (isVisible()) Recompute();
}

QString PointCloudView::status() const { return status_->text(); }

void PointCloudView::Recompute() {
  stale_ = false;
  QElapsedTimer timer;
  timer.start();
  annotation::DepthCloud depth;
  if (frame_) depth = annotation::ComputeDepthCloud(*frame_, box_, options_);
  cloud_ = std::move(depth.cloud);
  target_ = depth.target;
  occluder_ = depth.occluder;
  build_ms_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  timer.restart();
  Upload();
  upload_ms_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;

  const QLocale locale;
  if (!frame_) {
    status_->setText(tr("No frame"));
  } else if (cloud_.Size() == 0) {
    status_->setText(tr("No depth in this frame"));
  } else {
    QString text = tr("%1 points").arg(locale.toString(cloud_.Size()));
    if (!box_) {
      text += tr(" · no box on this frame");
    } else if (!target_.IsValid()) {
      text += tr(" · no depth in the box");
    } else {
      text += tr(" · target %1 (μ %2 m)")
                  .arg(locale.toString(targetCount()))
                  .arg(target_.mean_mm / 1000.0, 0, 'f', 2);
      text += tr(" · occluder %1").arg(locale.toString(occluderCount()));
      if (occluder_.IsValid()) text += tr(" (μ %1 m)").arg(occluder_.mean_mm / 1000.0, 0, 'f', 2);
    }
    text += tr(" · %1 ms").arg(build_ms_ + upload_ms_, 0, 'f', 1);
    status_->setText(text);
  }
  if (cloud_.Size() > 0 && (!camera_placed_ || !(frame_->camera == placed_for_))) {
    ResetView();  // the first cloud, or another camera: from the sensor
  } else {
    RenderIfVisible();
  }
}

void PointCloudView::Upload() {
  if (!vtk_) return;  // shown for the first time: Recompute uploads
  Vtk& v = *vtk_;
  const vtkIdType n = cloud_.Size();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("rgb");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  // One vertex cell per point: connectivity 0..n-1, all of size 1.
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  vtkIdType* ids = connectivity->GetPointer(0);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  uint8_t* rgb = colors->GetPointer(0);
  const std::vector<std::array<uint8_t, 3>> shown = annotation::PointColors(cloud_, highlight_);
  for (vtkIdType i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Eigen::Vector3f& p = cloud_.xyz[k];
    xyz[3 * i] = p.x();
    xyz[3 * i + 1] = p.y();
    xyz[3 * i + 2] = p.z();
    uint8_t* out = rgb + 3 * i;
    for (size_t j = 0; j < 3; ++j) out[j] = shown[k][j];
    ids[i] = i;
  }
  vtkNew<vtkCellArray> verts;
  verts->SetData(1, connectivity);
  v.cloud->Initialize();
  v.cloud->SetPoints(points);
  v.cloud->SetVerts(verts);
  v.cloud->GetPointData()->SetScalars(colors);
  v.cloud->Modified();

  // The frustum: near and far rectangles and the four edges joining them.
  if (!box_ || !box_->IsValid() || !frame_ || !frame_->camera.Check()) {
    v.frustum_actor->VisibilityOff();
    return;
  }
  const double far_m = target_.IsValid()
                           ? (target_.mean_mm + 3.0 * target_.sigma_mm) / 1000.0
                           : kFarWithoutTarget;
  const auto corners =
      tracking::BoxFrustum(*box_, frame_->camera, kFrustumNearM, std::max(far_m, kFrustumNearM));
  vtkNew<vtkPoints> frustum_points;
  for (const Eigen::Vector3d& c : corners) frustum_points->InsertNextPoint(c.x(), c.y(), c.z());
  vtkNew<vtkCellArray> lines;
  for (vtkIdType i = 0; i < 4; ++i) {
    const vtkIdType near_edge[2] = {i, (i + 1) % 4};
    const vtkIdType far_edge[2] = {4 + i, 4 + (i + 1) % 4};
    const vtkIdType side[2] = {i, 4 + i};
    lines->InsertNextCell(2, near_edge);
    lines->InsertNextCell(2, far_edge);
    lines->InsertNextCell(2, side);
  }
  v.frustum->Initialize();
  v.frustum->SetPoints(frustum_points);
  v.frustum->SetLines(lines);
  v.frustum->Modified();
  v.frustum_actor->VisibilityOn();
}

void PointCloudView::ResetView() {
  if (!vtk_ || !frame_ || !frame_->camera.Check()) return;
  camera_placed_ = true;
  placed_for_ = frame_->camera;
  const tracking::Intrinsics& k = frame_->camera;
  // Orbit and zoom centre on the target's points, else on the middle of the
  // cloud straight ahead.
  const Eigen::Vector3d focus = annotation::ViewFocus(cloud_);
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
  camera->SetViewUp(0.0, -1.0, 0.0);  // y down, as in the image
  camera->OrthogonalizeViewUp();
  // The colour camera's field of view, along the axis that fills the view
  // first: the whole image shows when the target is central.
  const double view_aspect = static_cast<double>(std::max(1, vtk_->widget->width())) /
                             std::max(1, vtk_->widget->height());
  const bool horizontal = view_aspect < static_cast<double>(k.width) / k.height;
  camera->SetUseHorizontalViewAngle(horizontal);
  camera->SetViewAngle(2.0 * std::atan(horizontal ? 0.5 * k.width / k.fx : 0.5 * k.height / k.fy) *
                       180.0 / kPi);
  vtk_->renderer->ResetCameraClippingRange();
  RenderIfVisible();
}

void PointCloudView::Orbit(double azimuth_deg, double elevation_deg) {
  if (!vtk_) return;
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->Azimuth(azimuth_deg);
  camera->Elevation(elevation_deg);
  camera->OrthogonalizeViewUp();
  vtk_->renderer->ResetCameraClippingRange();
  RenderIfVisible();
}

void PointCloudView::RenderIfVisible() {
  if (!vtk_) return;
  vtk_->renderer->ResetCameraClippingRange();
  if (isVisible()) vtk_->window->Render();
}

QImage PointCloudView::RenderToImage() {
  if (stale_ && isVisible()) Recompute();
  RenderIfVisible();
  return vtk_ ? vtk_->widget->grabFramebuffer() : QImage();
}

}  // namespace rgbd::ui
