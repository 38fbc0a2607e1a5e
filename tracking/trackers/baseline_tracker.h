#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/trackers/depth_model.h"
#include "tracking/trackers/flow_tracker.h"
#include "tracking/trackers/recovery_model.h"
#include "tracking/trackers/svm_detector.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {

// The paper's baseline RGBD tracker (section 2): a linear SVM on HOG of
// colour (and depth) run as a sliding window near the last position, an
// optical-flow tracker, their fusion c = c_d + alpha c_t r(t, d), a Gaussian
// model of the target's depth that drops candidates at the wrong depth and
// re-centres the chosen box, and occlusion handling: entering an occlusion
// state when the occlusion likelihood O_i is high and the detector unsure,
// an occluder model tracked by flow, candidates from the detector and from
// segmenting depth near the occluder, no box until one passes the recovery
// test, and no model update meanwhile.
//
// The four variants of section 4.4 are option sets: RGB (colour HOG), RGBD
// (colour and depth HOG), RGBOcc and RGBDOcc (the same with occlusion
// handling). All four use the depth model when the frames have depth.
struct BaselineOptions {
  // Depth HOG beside the colour HOG (RGBD and RGBDOcc).
  bool use_depth_features = true;
  // Occlusion detection and recovery (RGBOcc and RGBDOcc).
  bool handle_occlusion = true;
  // Candidate gating and re-centring by the target's depth model.
  bool use_depth_model = true;

  SvmDetectorOptions detector;  // detector.hog.use_depth follows use_depth_features
  FlowTrackerOptions flow;
  // The depth model's options; the box is re-centred 0.3 of the way to the
  // agreeing pixels' centroid (recentre_rate; the annotator's default is
  // 0.5): chosen by `rgbdtrack tune` on the tune split's odd seeds (50
  // sequences), 62.6 % success against 58.7 at 0.5 and 61.4 without
  // re-centring.
  DepthModelOptions depth = [] {
    DepthModelOptions d;
    d.recentre_rate = 0.3;
    return d;
  }();

  // Fusion weight alpha of the flow tracker's vote. 0: the flow predicts
  // where the detector searches but does not vote (the paper's 0.5 scored
  // 62.6 % on the tune split's odd seeds, 0 scored 64.4; chosen there by
  // `rgbdtrack tune`).
  double alpha = 0.0;
  // Detection searches a region this many times the box's size around the
  // position the flow predicts, at these scales of the last box.
  double search_factor = 2.0;
  std::vector<double> scales = {0.95, 1.0, 1.05};
  // The target's speed (px per frame; its box centre's displacement,
  // averaged at velocity_rate) moves the prediction when the flow fails,
  // and widens the search region by speed_search_margin times the speed on
  // each side: a target 20 px a frame fast leaves a region of twice its
  // size in one frame.
  double velocity_rate = 0.5;
  // speed_search_margin: 0 (off). On the tune split's odd seeds 0.6 scored
  // 65.3 % against 64.8, under the 1-point gain the tuner needs (values a
  // step apart differ by up to 2.5 points there: noise); and 1.5 63.5.
  double speed_search_margin = 0.0;
  // A box with depth on fewer than min_valid_depth of its pixels (a black
  // or shiny target, beyond the sensor's range) is not judged by its depth:
  // missing depth is no evidence of an occluder nor of another object. For
  // a target with so little depth at Init or Correct (the central half of
  // its box) the detector has no depth HOG (noise there) and there is no
  // occlusion state; what depth there is still gates the candidates,
  // re-centres, scales and tightens the box.
  double min_valid_depth = 0.3;
  // The flow's box predicts the position when c_t is at least this.
  double min_flow_confidence = 0.2;
  // Models are updated at a box whose detector confidence c_d is at least
  // this (and O_i below occlusion_enter), the SVM every update_interval
  // such frames (its hard negative mining is the costliest step).
  double update_min_confidence = 0.55;
  int update_interval = 3;
  // The SVM learns only a box that the model as Init (or the last Correct)
  // left it, the anchor, still gives at least this c_d: a box that drifted
  // onto something else would otherwise teach the model that (the trace of
  // the tune split's odd seeds: on 47 % of its frames with a box on
  // something else c_d was >= 0.8). 0: off. Chosen on the tune split with
  // recover_depth_past_occluder (session 12; the gains are in that
  // option's comment); 0.2 and 0.5 alone scored 67.8 and 69.4 on the odd
  // seeds, 0.3 alone 69.8 and 69.0 on the odd and even seeds (69.1, 68.85
  // off).
  double update_anchor_min_confidence = 0.3;
  // The target's depth Gaussian follows the chosen box at a lower c_d than
  // the other models: a target walking towards the camera under an unsure
  // detector must not become its own occluder.
  double follow_depth_min_confidence = 0.15;
  // The target's depth is predicted with a constant velocity (an alpha-beta
  // filter: the mean follows at depth.learning_rate, the velocity at this
  // gain of the mean's correction), so that a target moving in depth does
  // not fall behind its own model; without a measurement the velocity
  // decays by depth_velocity_decay per frame.
  double depth_velocity_gain = 0.2;
  double depth_velocity_decay = 0.8;
  // Occlusion state: entered when O_i > occlusion_enter and c_d of the best
  // candidate < occlusion_max_confidence, or when no candidate agrees with
  // the target's depth.
  // occlusion_enter: the tuner's pass in the current context (the tune
  // split's odd seeds, with calibrate_extent) scored 67.7 % at 0.49
  // against 66.7 at 0.35 (67.3 at 0.45, 64.9 at 0.55, 66.0 at 0.7, 65.6
  // at 0.25): under the 1-point rule, 0.35 stays.
  double occlusion_enter = 0.35;
  double occlusion_max_confidence = 0.6;
  // Below this fused confidence (c / (1 + alpha)) the tracker outputs no
  // box even outside the occlusion state. On the tune split's odd seeds 0
  // scored 64.8 % against 64.4 at 0.15, under the tuner's 1-point gain;
  // 0.15 stays (with 0 the demo's hidden person keeps a box on 26 of 26
  // frames, 0 of 26 with 0.15).
  double lost_confidence = 0.15;
  // Recovery: a candidate's area at least recover_min_area of the target's
  // area before the occlusion, at most recover_max_occluder_overlap of it
  // under the occluder's box, and c_d at least recover_min_confidence.
  // recover_min_confidence: the tuner's pass (odd tune seeds) found 0.45
  // best (66.7 %; 0.55 the same, 64.5 at 0.35, 60.2 at 0.225, 61.8 at
  // 0.9): recovering on a weaker detection costs more than it finds.
  double recover_min_area = 0.25;
  double recover_max_occluder_overlap = 0.35;
  // The occluder-overlap test keeps the occluder's edge from being taken
  // for the target; a candidate whose own depth is within this share of
  // the target's (and not the occluder's) is not the occluder, whatever
  // its overlap with the occluder's box (loose, or left behind by an
  // occluder that moved on). 0: never waived. Found in session 11's trace
  // of the occluded frames of the tune split (candidates at the target's
  // depth refused for their overlap held 1.0 % of its frames' right boxes
  // and no box of a hidden target); chosen there: 0.05, 0.1 and 0.15 all
  // gave 69.1 % on the odd seeds and 68.8 on the even (66.5 and 68.3 off;
  // 0.35, the whole depth test, 67.9 and 68.3).
  double recover_overlap_waiver_depth_change = 0.1;
  // A candidate's own depth (its recovery evidence) is fitted without the
  // pixels at the occluder's depth: a target coming out from behind the
  // occluder has the occluder in its box, and the occluder, nearer, was
  // the box's dominant nearest mode, so that the candidate looked like the
  // occluder and was refused (the trace of the tune split's odd seeds:
  // 4.5 % of its frames had a right candidate refused, mostly so). With
  // update_anchor_min_confidence 0.3, chosen together on the tune split:
  // 70.3 % on the odd seeds and 69.0 on the even against 69.1 and 68.85
  // (alone 69.6 and 68.8), confirmed on a third tune-side set never used
  // before, seeds 201-300, 66.6 against 64.9. With the frame that enters
  // the occlusion state reporting the visible part too (session 13): 70.7,
  // 69.3 and 67.0 on the three.
  bool recover_depth_past_occluder = true;
  double recover_min_confidence = 0.45;
  // A candidate with c_d at least recover_sure_confidence whose own depth
  // is within recover_overlap_waiver_depth_change of the target's needs
  // only a tenth of the target's area in view (not recover_min_area) and
  // no bound on its occluder overlap. Session 15's trace of the tune
  // split's 3,439 occluded frames: on 80 such a detection matched the
  // truth (a target walking out from behind the occluder) and was refused,
  // its own depth covering 15-23 % of the box (quartiles), mostly with the
  // occluder's box still over it; on 62 only wrong ones were. Chosen
  // on the tune split (odd / even seeds): 0.6 gave 72.4 % / 70.5 against
  // 70.7 / 69.3 off (0.55: 72.5 / 70.3; 0.7: 71.3 / 70.3; 0.6 with no
  // share floor 72.4 / 70.1).
  double recover_sure_confidence = 0.6;
  // When the best candidate's c_d is below redetect_confidence the detector
  // also searches the wider region of the occlusion state around the box.
  double redetect_confidence = 0.4;
  // While occluded and not recovered, the box around what is still
  // visible of the target (pixels at its depth near its last box, as
  // TightenToDepth finds them, not under the occluder's model) is reported
  // when it holds at least visible_part_min_agreement of that box's pixels:
  // the ground truth boxes the visible part of a half-hidden target, and
  // no box there is a miss. The models do not learn from it.
  bool report_visible_part = true;
  double visible_part_min_agreement = 0.1;
  // While occluded and not recovered, the visible part is sought around
  // the most confident candidate at the target's own depth (as the
  // recovery test's own_depth: not the occluder's, within
  // recover_overlap_waiver_depth_change) with c_d at least
  // visible_part_candidate_confidence, instead of the box the state froze
  // at its entry: the target walks on behind the occluder. Session 16's
  // tune split (odd / even seeds): 72.9 % / 71.8 against 72.4 / 70.5 with
  // the frozen box (0.1: 72.8 / 71.6; 0.3: 72.9 / 71.3; 0.45: 72.5 / 70.6);
  // on seeds 201-300, not used to choose, 67.4 -> 68.8.
  bool visible_part_follows_candidates = true;
  double visible_part_candidate_confidence = 0.2;
  // While occluded the search region starts at this many times the target's
  // size around the occluder and the last box and grows by
  // recovery_search_growth a frame.
  double recovery_search_factor = 3.0;
  double recovery_search_growth = 0.1;
  double max_recovery_search_factor = 8.0;
  // The occluded search's own growth and largest size (the weak-detection
  // search of Track keeps the two above): the recovery test is stricter
  // than Track's choice, so the region may reach further, up to the whole
  // image. Both searched on tuneA (session 9, `tune --params
  // occluded_search_growth,max_occluded_search_factor`): growth 0 / 0.05 /
  // 0.1 / 0.2 gave 62.7 / 65.1 / 66.6 / 64.9 %, the largest factor 4 / 8 /
  // 16 gave 65.6 / 66.6 / 66.5 %: the values of the weak-detection search
  // are the best found.
  double occluded_search_growth = 0.1;
  double max_occluded_search_factor = 8.0;
  // With learned_recovery the recovery test is a logistic model of each
  // candidate's evidence (recovery_model.h) instead of the recover_*
  // thresholds: the candidate of highest probability recovers when it
  // reaches recover_min_probability. `rgbdtrack tune --fit-recovery` fits
  // the model on a tune split. Off: fitted on tuneA (2 rounds, labels with
  // the target mostly in sight), its best threshold 0.6 gave 63.2 % on
  // tuneA and 64.0 on tuneB against the thresholds' 66.5 and 68.3.
  bool learned_recovery = false;
  double recover_min_probability = 0.5;
  RecoveryModel recovery_model;
  // The box reported is the minimal box around the pixels near the tracked
  // box (grown by tighten_context of its size) whose depth agrees with the
  // target, as the ground truth is the minimal box around the visible part;
  // adapt_box makes that the box the models track too.
  bool tighten_output = true;
  bool adapt_box = false;
  double adapt_rate = 0.3;
  double tighten_context = 0.1;
  // With calibrate_extent the depth spread the reported box keeps is
  // measured on the start box (the least multiple of the target's sigma,
  // up to 4, whose tightening keeps 90 % of it) instead of the target's
  // sigma: a target deep in depth (an animal facing the camera) spans more
  // than its nearest mode, and the ground truth boxes all of it. Chosen on
  // the tune split: RGBDOcc 64.4 -> 66.7 % on its odd seeds, 66.5 -> 68.3
  // on its even seeds.
  bool calibrate_extent = true;
  // TightenToDepth's min_fill: a column (row) belongs to the target when it
  // holds this fraction of the fullest one's agreeing pixels. Low enough to
  // keep a person's arms and a carried bag (the ground truth boxes them);
  // 0.2 cut them off and cost 8 points of success on the suite. Since the
  // floor's rows are skipped, 0.02 keeps an outstretched arm (0.05 did not:
  // 10.5 against 8.9 corrections per 100 frames in `effort`); since the
  // ground is skipped too, 0.01 keeps a tail (6.2 against 6.0).
  double tighten_min_fill = 0.01;
  // A candidate (and the reported box) agrees with the target's depth when
  // depth.min_agreement of its pixels do, or this share of the agreement of
  // the box the tracker started from (Init or Correct), if that is less: a
  // person mostly behind a cabinet fills little of the box that bounds what
  // is visible of them.
  double min_agreement_share = 0.5;
  // At each model update the box's size moves depth_scale_rate of the way
  // to the size the target had at the start (or at its last recovery) times
  // mu_then / mu_now: a rigid target's size from its depth.
  bool scale_from_depth = true;
  double depth_scale_rate = 0.2;
  // Correct(): a box whose aspect differs from the tracked one's by more
  // than this factor retrains the SVM from scratch.
  double max_correction_aspect_change = 1.2;

  bool Check() const;
};

// The variants by name ("rgb", "rgbd", "rgbocc", "rgbdocc", any case);
// throws std::invalid_argument for another name.
BaselineOptions BaselineVariant(const std::string& name);

// What the tracker concluded in the last Update(), for the annotator's
// depth panel and the inspection views.
struct BaselineState {
  // How the last Update() ended: why a frame has its box, or none.
  enum class Outcome {
    kStarted,      // Init() or Correct(), no Update() since
    kTracked,      // a candidate agreed with the target's depth: its box
    kLost,         // outside the occlusion state, too unsure for a box
    kNoCandidate,  // no candidate at the target's depth: occlusion entered
    kCovered,      // an unsure detector and a nearer surface: occlusion entered
    kOccluded,     // in the occlusion state, no candidate passed the recovery test
    kRecovered,    // a candidate passed the recovery test
  };
  Outcome outcome = Outcome::kStarted;
  bool occluded = false;
  double occlusion_likelihood = 0.0;  // O_i of the last box
  DepthGaussian target;
  DepthGaussian occluder;             // valid while occluded
  MaybeBox occluder_box;
  MaybeBox model_box;                 // the box the models track
  double detector_confidence = 0.0;   // c_d of the chosen candidate
  double flow_confidence = 0.0;       // c_t
  int num_candidates = 0;
};

// The outcome's name in traces: "started", "tracked", "lost",
// "no_candidate", "covered", "occluded", "recovered".
const char* OutcomeName(BaselineState::Outcome outcome);

class BaselineTracker : public Tracker {
 public:
  // Throws std::invalid_argument when !options.Check().
  explicit BaselineTracker(const BaselineOptions& options, std::string name = "rgbdocc");

  std::string Name() const override { return name_; }
  void Init(const RgbdFrame& frame, const Box& box) override;
  TrackResult Update(const RgbdFrame& frame) override;
  // A box: a new positive of the SVM, with hard negatives around it (a
  // fresh SVM when the target's shape changed by more than
  // max_correction_aspect_change), and the target's depth refitted as the
  // whole surface that touches the drawn box's sides
  // (FitVisibleTargetDepth: the box around a person holds more wall than
  // person, and the box around a half-hidden animal its occluder); while
  // occluded, a box under recover_min_area of the target's area only
  // lets the search go on (a sliver of a target still mostly hidden).
  // None: the occlusion state, which searches for the target; false (give
  // up) without occlusion handling or a depth model.
  bool Correct(const RgbdFrame& frame, const MaybeBox& box) override;

  // outcome, occluded, O_i, c_d, c_t, candidates, the target's and the
  // occluder's depth (mean and sigma in mm, 0 when there is none), the
  // box the models track.
  std::vector<TraceField> Trace() const override;

  const BaselineOptions& Options() const { return options_; }
  const BaselineState& State() const { return state_; }

  // With recording on, the candidates the recovery test weighed on the
  // last Update when it ran in the occlusion state (empty otherwise), each
  // with all its evidence: what the tuner fits the learned recovery test
  // on. Off (the default), the hand-set test skips the depth fit of a
  // candidate its c_d already rejects, and nothing is kept.
  struct RecoveryCandidate {
    Box box;
    RecoveryEvidence evidence;
  };
  void RecordRecoveryCandidates(bool on) { record_recovery_candidates_ = on; }
  const std::vector<RecoveryCandidate>& RecoveryCandidates() const { return recovery_candidates_; }

 private:
  struct Candidate {
    Box box;
    double detector = 0.0;  // c_d
    double fused = 0.0;     // c
  };

  TrackResult Track(const RgbdFrame& frame, const cv::Mat& gray);
  TrackResult SearchWhileOccluded(const RgbdFrame& frame, const cv::Mat& gray);
  RecoveryEvidence Evidence(const RgbdFrame& frame, const Candidate& c, bool segmentation,
                            DepthGaussian* own) const;
  bool PassesRecoveryTest(const RecoveryEvidence& e) const;
  void EnterOcclusion(const RgbdFrame& frame, const Box& box);
  // A depth within 2.5 of the occluder's sigmas of its mean (state_.occluder
  // must be valid). Comparing the target's and the occluder's Gaussians
  // instead (the nearer in sigmas wins) lost 0.7 points on the tune split's
  // odd seeds, twice.
  bool IsOccluderDepth(double depth_mm) const;
  // Whether the depth of `box` says something (see min_valid_depth).
  bool DepthReadable(const RgbdFrame& frame, const Box& box) const;
  // Init() and Correct(): tracking starts from box_ and `target` (the
  // target's area, the scale reference, the per-frame state), not occluded.
  void StartFrom(const RgbdFrame& frame, const DepthGaussian& target);
  // The checks of Init(): the box clipped to the image.
  Box CheckedBox(const RgbdFrame& frame, const Box& box, const char* caller) const;
  // Takes `followed` as the target's depth model (rescaling box_ by the
  // depth change)
  // and, every update_interval calls, the SVM.
  void UpdateModels(const RgbdFrame& frame, const DepthGaussian& followed);
  bool HasDepth(const RgbdFrame& frame) const;
  std::vector<Candidate> SegmentationCandidates(const RgbdFrame& frame,
                                                const cv::Rect& region) const;
  TrackResult Output(const Box& box, double confidence) const;
  // While occluded: the box around what is visible of the target near
  // box_ (see report_visible_part), none when too little is.
  MaybeBox VisiblePart(const RgbdFrame& frame, const Box& around) const;
  // The result of a frame in the occlusion state, the one that enters it
  // included: the visible part (report_visible_part), or none.
  TrackResult WhileOccluded(const RgbdFrame& frame, const Box* around = nullptr) const;
  // Takes box_ and the target's depth as the reference of scale_from_depth.
  void SetReference();
  // The box to report for the tracked `box` (see tighten_output).
  Box Reported(const RgbdFrame& frame, const Box& box) const;

  BaselineOptions options_;
  std::string name_;
  SvmDetector detector_;
  SvmDetector anchor_;  // detector_'s model as Init / Correct left it
  BaselineState state_;
  Box box_;                  // the target's box (the models' reference)
  double target_area_ = 0.0; // area before the occlusion
  cv::Size2d reference_size_;
  double reference_depth_mm_ = 0.0;
  int occluded_frames_ = 0;
  double extent_sigma_mm_ = 0.0;  // the target's depth spread at Init / Correct
  double min_agreement_ = 0.0;  // set by StartFrom; see BaselineOptions::min_agreement_share
  int weak_frames_ = 0;      // consecutive frames of a weak best detection
  double depth_velocity_mm_ = 0.0;  // of the target's mean, per frame
  cv::Point2d velocity_;           // of box_'s centre, px per frame
  bool record_recovery_candidates_ = false;
  std::vector<RecoveryCandidate> recovery_candidates_;
  // The sensor barely reads the target (see min_valid_depth): no depth
  // HOG, no occlusion state.
  bool sparse_depth_ = false;
  int updates_ = 0;
  cv::Mat previous_gray_;
  int width_ = 0;
  int height_ = 0;
  bool initialised_ = false;
};

// The hand-set recovery test of a candidate's evidence under `options`
// (section 2.2 with this project's additions; the learned test is
// options.recovery_model).
bool PassesHandSetRecoveryTest(const BaselineOptions& options, const RecoveryEvidence& e);
// A candidate whose own depth is the target's: fitted, not the occluder's,
// within recover_overlap_waiver_depth_change of the target's.
bool AtTargetsOwnDepth(const BaselineOptions& options, const RecoveryEvidence& e);

std::unique_ptr<Tracker> CreateBaselineTracker(const std::string& variant);

}  // namespace rgbd::tracking
