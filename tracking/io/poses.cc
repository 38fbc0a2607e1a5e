#include "tracking/io/poses.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/sequence_info.h"
#include "tracking/io/tum_format.h"

namespace rgbd::tracking {
namespace {

// No recording spans a thousand kilometres: a bigger coordinate is garbage
// (and would make every projection overflow).
constexpr double kMaxTranslationM = 1e6;
// A 4x4 matrix in text is under 200 bytes; ScanNet's are ~120.
constexpr std::uintmax_t kMaxPoseFileBytes = 4096;

bool IsNonFiniteWord(const std::string& field) {
  const std::string word = ToLower(field);
  const std::size_t start = (!word.empty() && (word[0] == '-' || word[0] == '+')) ? 1 : 0;
  const std::string rest = word.substr(start);
  return rest == "inf" || rest == "infinity" || rest == "nan";
}

}  // namespace

int CameraTrajectory::Count() const {
  if (IsTimed()) return static_cast<int>(timed.size());
  int count = 0;
  for (const auto& pose : per_frame) count += pose ? 1 : 0;
  return count;
}

bool PoseInterpolationOptions::Check() const {
  return std::isfinite(time_offset_s) && std::fabs(time_offset_s) < 1e5 && max_gap_s > 0.0 &&
         std::isfinite(max_gap_s);
}

CameraTrajectory ReadTumTrajectory(const std::filesystem::path& file) {
  CameraTrajectory trajectory;
  static const std::vector<std::string> kNames = {
      "timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  for (const NumberedLine& line : ReadDataLines(file)) {
    const std::vector<std::string> fields = SplitFields(line.text, ' ');
    if (fields.size() != 8) {
      throw DataError(file.string(), line.number,
                      "expected \"timestamp tx ty tz qx qy qz qw\" (8 numbers), found " +
                          std::to_string(fields.size()) + " fields");
    }
    TimedPose pose;
    pose.timestamp_us = ParseTumTimestampUs(fields[0], file, line.number);
    double v[7];
    for (int i = 0; i < 7; ++i) {
      v[i] = ParseNumber(fields[static_cast<std::size_t>(i) + 1], file, line.number,
                         kNames[static_cast<std::size_t>(i) + 1].c_str());
      if (std::isnan(v[i])) {
        throw DataError(file.string(), line.number,
                        kNames[static_cast<std::size_t>(i) + 1] + " is NaN");
      }
    }
    for (int i = 0; i < 3; ++i) {
      if (std::fabs(v[i]) > kMaxTranslationM) {
        throw DataError(file.string(), line.number,
                        "translation " + kNames[static_cast<std::size_t>(i) + 1] + " = " +
                            FormatNumber(v[i]) + " m is beyond 1e6 m");
      }
    }
    pose.translation = Eigen::Vector3d(v[0], v[1], v[2]);
    // Eigen's constructor takes w first.
    pose.rotation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    const double norm = pose.rotation.norm();
    if (!(std::fabs(norm - 1.0) <= 0.01)) {
      throw DataError(file.string(), line.number,
                      "the quaternion qx qy qz qw is not a rotation: its norm is " +
                          FormatNumber(norm) + ", not 1");
    }
    pose.rotation.normalize();
    if (!trajectory.timed.empty() && pose.timestamp_us <= trajectory.timed.back().timestamp_us) {
      throw DataError(file.string(), line.number,
                      "timestamp " + fields[0] + " does not come after the previous line's");
    }
    trajectory.timed.push_back(pose);
  }
  if (trajectory.timed.empty()) {
    throw DataError(file.string(), "no poses (expected \"timestamp tx ty tz qx qy qz qw\" lines)");
  }
  return trajectory;
}

std::optional<Eigen::Isometry3d> ReadPoseMatrix(const std::filesystem::path& file) {
  std::error_code error;
  if (IsFile(file)) {
    const std::uintmax_t bytes = std::filesystem::file_size(file, error);
    if (!error && bytes > kMaxPoseFileBytes) {
      throw DataError(file.string(), "is " + std::to_string(bytes) +
                                         " bytes, too big for a 4x4 pose (at most 4096)");
    }
  }
  const std::vector<NumberedLine> lines = ReadDataLines(file);
  if (lines.size() != 4) {
    throw DataError(file.string(), lines.empty() ? 0 : lines.back().number,
                    "expected 4 rows of 4 numbers (a 4x4 camera-to-world matrix), found " +
                        std::to_string(lines.size()) + " rows");
  }
  Eigen::Matrix4d m;
  bool finite = true;
  for (int r = 0; r < 4; ++r) {
    const NumberedLine& line = lines[static_cast<std::size_t>(r)];
    const std::vector<std::string> fields = SplitFields(line.text, ' ');
    if (fields.size() != 4) {
      throw DataError(file.string(), line.number,
                      "expected 4 numbers in a row of the matrix, found " +
                          std::to_string(fields.size()));
    }
    for (int c = 0; c < 4; ++c) {
      const std::string& field = fields[static_cast<std::size_t>(c)];
      if (IsNonFiniteWord(field)) {
        finite = false;
        m(r, c) = 0.0;
        continue;
      }
      const std::string name = "m" + std::to_string(r) + std::to_string(c);
      m(r, c) = ParseNumber(field, file, line.number, name.c_str());
      if (std::isnan(m(r, c))) finite = false;
    }
  }
  if (!finite) return std::nullopt;  // ScanNet's "tracking failed here"
  const int last = lines[3].number;
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6) {
    throw DataError(file.string(), last, "the last row of a rigid transform must be 0 0 0 1");
  }
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  const double orthogonality =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(orthogonality <= 1e-3) || !(std::fabs(rotation.determinant() - 1.0) <= 1e-3)) {
    throw DataError(file.string(), lines[0].number,
                    "the top-left 3x3 block is not a rotation (not orthonormal with "
                    "determinant 1)");
  }
  if (m.topRightCorner<3, 1>().cwiseAbs().maxCoeff() > kMaxTranslationM) {
    throw DataError(file.string(), lines[0].number, "translation beyond 1e6 m");
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Re-orthonormalised: the file's 6 or so digits are not exactly a rotation.
  pose.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  pose.translation() = m.topRightCorner<3, 1>();
  return pose;
}

CameraTrajectory ReadPerFramePoses(const std::filesystem::path& dir, int num_frames) {
  if (!IsFolder(dir)) throw DataError(dir.string(), "is not a folder of per-frame poses");
  if (num_frames < 0) throw std::invalid_argument("ReadPerFramePoses: negative num_frames");
  CheckFrameCount(static_cast<std::size_t>(num_frames), dir);
  CameraTrajectory trajectory;
  trajectory.per_frame.resize(static_cast<std::size_t>(num_frames));
  FolderResolver folder(dir);
  int files = 0;
  int invalid = 0;
  for (int i = 0; i < num_frames; ++i) {
    char scannet_sens[64];
    std::snprintf(scannet_sens, sizeof scannet_sens, "frame-%06d.pose.txt", i);
    for (const std::string& name : {std::to_string(i) + ".txt", std::string(scannet_sens)}) {
      const std::filesystem::path file = folder.Resolve(name, dir, 0);
      if (!IsFile(file)) {
        RequireFileIfPresent(file);
        continue;
      }
      ++files;
      trajectory.per_frame[static_cast<std::size_t>(i)] = ReadPoseMatrix(file);
      if (!trajectory.per_frame[static_cast<std::size_t>(i)]) ++invalid;
      break;
    }
  }
  if (files == 0) {
    throw DataError(dir.string(), "holds no pose file of the " + std::to_string(num_frames) +
                                      " frames (expected <n>.txt or frame-<n>.pose.txt, n "
                                      "from 0)");
  }
  if (invalid > 0) {
    LogWarning(dir.string() + ": " + std::to_string(invalid) +
               " pose files hold an invalid pose (-inf or nan); those frames have none");
  }
  return trajectory;
}

CameraTrajectory ReadTrajectory(const std::filesystem::path& path, int num_frames) {
  if (IsFolder(path)) return ReadPerFramePoses(path, num_frames);
  return ReadTumTrajectory(path);
}

std::optional<Eigen::Isometry3d> InterpolatePose(const std::vector<TimedPose>& poses,
                                                 int64_t time_us,
                                                 const PoseInterpolationOptions& options) {
  if (!options.Check()) throw std::invalid_argument("InterpolatePose: invalid options");
  if (poses.empty()) return std::nullopt;
  // In microseconds as a double from the first sample: exact enough (a
  // double holds 2^53 us, 285 years) and free of int64 overflow.
  const double t = static_cast<double>(time_us - poses.front().timestamp_us) +
                   options.time_offset_s * 1e6;
  const double max_gap_us = options.max_gap_s * 1e6;
  const auto time_of = [&](std::size_t i) {
    return static_cast<double>(poses[i].timestamp_us - poses.front().timestamp_us);
  };
  const auto pose_of = [](const TimedPose& p) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = p.rotation.toRotationMatrix();
    pose.translation() = p.translation;
    return pose;
  };
  const double last = time_of(poses.size() - 1);
  if (t < -0.5 * max_gap_us || t > last + 0.5 * max_gap_us) return std::nullopt;
  if (t <= 0.0) return pose_of(poses.front());
  if (t >= last) return pose_of(poses.back());
  // The first sample after t.
  std::size_t lo = 0;
  std::size_t hi = poses.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (time_of(mid) <= t ? lo : hi) = mid;
  }
  const double t0 = time_of(lo);
  const double t1 = time_of(hi);
  if (t1 - t0 > max_gap_us) return std::nullopt;
  const double a = (t - t0) / (t1 - t0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = poses[lo].rotation.slerp(a, poses[hi].rotation).toRotationMatrix();
  pose.translation() = (1.0 - a) * poses[lo].translation + a * poses[hi].translation;
  return pose;
}

std::optional<Eigen::Isometry3d> PoseOfFrame(const CameraTrajectory& trajectory,
                                             int index,
                                             int64_t time_us,
                                             const PoseInterpolationOptions& options) {
  if (trajectory.IsTimed()) return InterpolatePose(trajectory.timed, time_us, options);
  if (index < 0 || index >= static_cast<int>(trajectory.per_frame.size())) return std::nullopt;
  return trajectory.per_frame[static_cast<std::size_t>(index)];
}

}  // namespace rgbd::tracking
