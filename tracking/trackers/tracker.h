#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {

// One interface for every tracker: the paper's baseline in its four variants
// and OpenCV's trackers; the annotator's proposals come through it too.
// A lost or occluded target is a normal result (a TrackResult without a
// box), not an error.
class Tracker {
 public:
  virtual ~Tracker() = default;

  // The name it was created with, in lower case ("rgbdocc", "kcf", ...).
  virtual std::string Name() const = 0;

  // Starts tracking the target in `box` of `frame`; may be called again to
  // re-initialise (the annotator does after a correction). Throws
  // std::invalid_argument when the box is invalid or outside the frame.
  virtual void Init(const RgbdFrame& frame, const Box& box) = 0;

  // The target in the next frame: a box with a confidence in [0, 1], or no
  // box when the tracker says the target is not visible.
  virtual TrackResult Update(const RgbdFrame& frame) = 0;

  // The annotator's correction of the frame last given to Init() or
  // Update(): the true box there, or none when the target is not visible
  // (fully occluded or out of view). Returns whether the tracker goes on:
  // after false, Update() must wait for the next Init(). The default
  // re-initialises from a box and gives up without one (a tracker that
  // cannot look for a lost target would only propose the background);
  // trackers that can keep what they learnt and search override it. Throws
  // std::invalid_argument as Init() does for a box it cannot take.
  virtual bool Correct(const RgbdFrame& frame, const MaybeBox& box);

  // What the tracker concluded in the last Init() or Update(), as named
  // values (the same names in the same order after every call), for
  // `rgbdtrack track --trace`: why a frame got its box, or none. Empty
  // (the default) for a tracker that says nothing beyond its result.
  struct TraceField {
    std::string name;
    std::string value;
  };
  virtual std::vector<TraceField> Trace() const { return {}; }
};

// Every name CreateTracker accepts, in a stable order.
std::vector<std::string> TrackerNames();

// A tracker with default options by name (case-insensitive). Throws
// std::invalid_argument naming the known trackers for an unknown name.
std::unique_ptr<Tracker> CreateTracker(const std::string& name);

}  // namespace rgbd::tracking
