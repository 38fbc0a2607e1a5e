#pragma once

#include <QSignalSpy>
#include <QString>
#include <QThread>
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "tracking/io/ptb_format.h"
#include "ui/job_runner.h"

namespace rgbd::test {

// A small PTB sequence on disk: 32x24 frames whose colour's green channel is
// 40 * index and whose depth is 1000 + 100 * index mm; ground truth boxes
// move right one pixel a frame, and frame 2 has none (fully occluded).
inline std::filesystem::path WriteTinyPtbSequence(const std::filesystem::path& parent,
                                                  const std::string& name, int frames) {
  const auto dir = parent / name;
  tracking::Intrinsics camera;
  camera.width = 32;
  camera.height = 24;
  camera.cx = 16;
  camera.cy = 12;
  tracking::PtbSequenceWriter writer(dir, camera);
  std::vector<tracking::MaybeBox> truth;
  for (int i = 0; i < frames; ++i) {
    tracking::RgbdFrame frame;
    frame.index = i;
    frame.camera = camera;
    frame.color = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 40 * i % 256, 200));
    frame.depth = cv::Mat(24, 32, CV_16UC1, cv::Scalar(1000 + 100 * i));
    frame.color_timestamp_us = i * 33333;
    frame.depth_timestamp_us = i * 33333;
    writer.Append(frame);
    if (i == 2) {
      truth.push_back(std::nullopt);
    } else {
      truth.push_back(tracking::Box{4.0 + i, 5, 10, 8});
    }
  }
  writer.SetGroundTruth(truth);
  writer.SetInitBox(tracking::Box{4, 5, 10, 8});
  writer.Finish();
  return dir;
}

// Keeps `jobs` busy with a job called `name` until Finish() or the end of
// its scope, for what the window does while another job runs. Declare it
// after the window that owns `jobs`: JobRunner waits for the job when it dies.
class BusyJob {
 public:
  BusyJob(ui::JobRunner* jobs, const QString& name) : jobs_(jobs) {
    started_ = jobs->Start(name, [release = release_](const tracking::ProgressCallback&) {
      while (!release->load()) QThread::msleep(1);
    });
  }
  ~BusyJob() { Finish(); }
  BusyJob(const BusyJob&) = delete;
  BusyJob& operator=(const BusyJob&) = delete;

  bool started() const { return started_; }
  // Lets the job end; true once its finished() has been delivered (with
  // every slot connected to it).
  bool Finish() {
    if (!started_ || release_->load()) return true;
    QSignalSpy finished(jobs_, &ui::JobRunner::finished);
    release_->store(true);
    return finished.wait(5000);
  }

 private:
  ui::JobRunner* jobs_;
  std::shared_ptr<std::atomic<bool>> release_ = std::make_shared<std::atomic<bool>>(false);
  bool started_ = false;
};

}  // namespace rgbd::test
