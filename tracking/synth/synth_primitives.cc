#include "tracking/synth/synth_render.h"

#include <cmath>

// The shape factories of SynthPrimitive.

namespace rgbd::tracking {

Eigen::Matrix3d SynthFrameFromZ(const Eigen::Vector3d& z_axis) {
  const Eigen::Vector3d z = z_axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

namespace {
SynthPrimitive MakePrimitive(SynthShape shape,
                             const Eigen::Isometry3d& pose,
                             const Eigen::Vector3d& size,
                             const SynthMaterial& material,
                             uint16_t id) {
  SynthPrimitive p;
  p.shape = shape;
  p.pose = pose;
  p.size = size;
  p.material = material;
  p.id = id;
  return p;
}
}  // namespace

SynthPrimitive SynthSphere(const Eigen::Vector3d& center,
                           double radius,
                           const SynthMaterial& material,
                           uint16_t id) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = center;
  return MakePrimitive(SynthShape::kEllipsoid, pose, Eigen::Vector3d::Constant(radius), material,
                       id);
}

SynthPrimitive SynthEllipsoid(const Eigen::Isometry3d& pose,
                              const Eigen::Vector3d& semi_axes,
                              const SynthMaterial& material,
                              uint16_t id) {
  return MakePrimitive(SynthShape::kEllipsoid, pose, semi_axes, material, id);
}

SynthPrimitive SynthBox(const Eigen::Isometry3d& pose,
                        const Eigen::Vector3d& half_extents,
                        const SynthMaterial& material,
                        uint16_t id) {
  return MakePrimitive(SynthShape::kBox, pose, half_extents, material, id);
}

namespace {
SynthPrimitive SegmentPrimitive(SynthShape shape,
                                const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b,
                                double radius,
                                const SynthMaterial& material,
                                uint16_t id) {
  SynthPrimitive p;
  p.shape = shape;
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  p.pose.linear() = length > 1e-12 ? SynthFrameFromZ(axis) : Eigen::Matrix3d::Identity();
  p.pose.translation() = 0.5 * (a + b);
  p.size = {radius, radius, 0.5 * length};
  p.material = material;
  p.id = id;
  return p;
}
}  // namespace

SynthPrimitive SynthCapsule(const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b,
                            double radius,
                            const SynthMaterial& material,
                            uint16_t id) {
  return SegmentPrimitive(SynthShape::kCapsule, a, b, radius, material, id);
}

SynthPrimitive SynthCylinder(const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             double radius,
                             const SynthMaterial& material,
                             uint16_t id) {
  return SegmentPrimitive(SynthShape::kCylinder, a, b, radius, material, id);
}

SynthPrimitive SynthQuad(const Eigen::Vector3d& center,
                         const Eigen::Vector3d& axis_u,
                         const Eigen::Vector3d& axis_v,
                         double half_u,
                         double half_v,
                         const SynthMaterial& material,
                         uint16_t id) {
  SynthPrimitive p;
  p.shape = SynthShape::kQuad;
  const Eigen::Vector3d u = axis_u.normalized();
  const Eigen::Vector3d v = (axis_v - axis_v.dot(u) * u).normalized();
  p.pose.linear().col(0) = u;
  p.pose.linear().col(1) = v;
  p.pose.linear().col(2) = u.cross(v);
  p.pose.translation() = center;
  p.size = {half_u, half_v, 0.0};
  p.material = material;
  p.id = id;
  return p;
}

}  // namespace rgbd::tracking
