// What the annotator's window costs the person using it, measured on the real
// ui::MainWindow (issue 17 item 1): opening a sequence until its first frame
// is painted (150, 1,000 and 10,000 frames), the next frame (F) with a warm
// and a cold frame cache, scrubbing the slider, Enter and the next frame with
// RGBDOcc proposing, the depth dock and the 3D view per frame, and the peak
// memory. Prints one table of figures beside their goals; nothing is asserted
// (speed is measured, never tested: the smoke test only checks the rows).
//
// A latency runs from the input (a key press through Qt's shortcut path, a
// slider move) until the frame view has been painted and the event loop is
// back: an event filter sees the view's Paint event and posts a call, which
// runs once the paint and the window's flush have returned. No sleeps are
// timed; waits for the cache (a warm sample needs its frame prefetched) are
// outside the timed span.
//
// The 150-frame sequence is the demo (tracking/synth); the 1,000 and
// 10,000-frame ones list those frames over and over in their frames.json, the
// image files hard links to the demo's, so that they cost no disk. The PNG
// bytes are then in the OS page cache: a "cold" frame is one the frame cache
// has not decoded, not one read from a cold disk.
//
// Needs a display for the 3D view (VTK needs OpenGL): run it under
// `xvfb-run -a` (scripts/gui_bench.sh does). Without one it runs on Qt's
// offscreen platform and the 3D rows say they were skipped.
#include <sys/resource.h>
#include <time.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "annotation/annotation_session.h"
#include "tracking/core/logging.h"
#include "tracking/io/sequence.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/synth/synth_suite.h"
#include "ui/annotation_controller.h"
#include "ui/depth_histogram_panel.h"
#include "ui/frame_view.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/resources.h"
#include "ui/sequence_controller.h"

namespace rgbd::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// CPU time of the calling thread: what of a stall is its own work, not
// waiting for a core on a busy machine.
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// ---- options and the table -------------------------------------------------

struct Options {
  int frames = 10000;  // the longest sequence opened; 150 or less: the demo only
  bool quick = false;  // a few samples a row (the smoke test)
  int scrub_ms = 2000;     // how long the hand takes to drag across the slider
  int mouse_interval_ms = 8;  // a 125 Hz mouse
  std::string work_dir;    // empty: a temporary folder, removed at the end
  // The parts to run (open, next, scrub, proposals, panels); empty: all. The
  // others' rows say they were skipped (for profiling one part).
  std::set<std::string> only;
};

// The rows, in print order; every run prints each of them, with a figure or
// why it has none.
const std::vector<std::string>& RowNames() {
  static const std::vector<std::string> names = {
      "open 150 frames, first open",
      "open 150 frames, re-open",
      "open 1,000 frames, first open",
      "open 1,000 frames, re-open",
      "open 10,000 frames, first open",
      "open 10,000 frames, re-open",
      "next frame (F), warm cache",
      "next frame (F), cold cache",
      "scrub slider: frames shown per second",
      "scrub slider: frames skipped",
      "scrub slider: longest GUI-thread stall",
      "first proposal (RGBDOcc init + update)",
      "next frame (F) with RGBDOcc proposal",
      "Enter (accept proposal)",
      "Enter + F to next proposal painted",
      "F warm, depth dock and 3D hidden",
      "F warm, depth dock shown",
      "depth dock update per frame",
      "F warm, 3D view shown",
      "3D view update per frame",
      "peak memory (ru_maxrss)",
  };
  return names;
}

struct Row {
  std::string figure;
  std::string goal = "—";
  std::string verdict;  // "met", "MISSED" or empty (no goal)
};

class Table {
 public:
  void Set(const std::string& name, Row row) { rows_[name] = std::move(row); }
  void Skip(const std::string& name, const std::string& why) { rows_[name] = Row{why, "—", ""}; }
  bool Has(const std::string& name) const { return rows_.count(name) > 0; }
  // Prints every row; false when one was never set (a bug of this program).
  bool Print(std::ostream& out) const {
    bool complete = true;
    out << "\n| measurement | figure | goal | |\n|---|---|---|---|\n";
    for (const std::string& name : RowNames()) {
      const auto it = rows_.find(name);
      if (it == rows_.end()) {
        out << "| " << name << " | (not measured) | | |\n";
        complete = false;
        continue;
      }
      out << "| " << name << " | " << it->second.figure << " | " << it->second.goal << " | "
          << it->second.verdict << " |\n";
    }
    return complete;
  }

 private:
  std::map<std::string, Row> rows_;
};

struct Summary {
  int n = 0;
  double median = 0, p95 = 0, max = 0, mean = 0;
};

Summary Summarize(std::vector<double> v) {
  Summary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(v.size())))];
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

std::string Fixed(double value, int decimals = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string Describe(const Summary& s, const char* unit = "ms") {
  if (s.n == 0) return "no sample";
  return "median " + Fixed(s.median) + " " + unit + ", p95 " + Fixed(s.p95) + ", max " +
         Fixed(s.max) + " (n " + std::to_string(s.n) + ")";
}

// A latency row checked on its 95th percentile: what a person feels is the
// slow presses, not the typical one.
Row LatencyRow(const Summary& s, double goal_ms) {
  Row row{Describe(s), "p95 ≤ " + Fixed(goal_ms, 0) + " ms", ""};
  if (s.n > 0) row.verdict = s.p95 <= goal_ms ? "met" : "MISSED";
  return row;
}

// ---- the sequences ----------------------------------------------------------

void HardLinkOrCopy(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::create_hard_link(from, to, error);
  if (error) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// A PTB sequence in `dst` of `length` frames that are those of `src` over and
// over: frames.json's four arrays repeat src's (so frame i names src's frame
// i % n), rgb/ and depth/ hold hard links to src's files. With
// `with_truth`, the ground truth repeats too; without, only init.txt is
// copied (an annotation to start from scratch).
void MakeCycledSequence(const fs::path& src, const fs::path& dst, int length, bool with_truth) {
  fs::remove_all(dst);
  fs::create_directories(dst);
  for (const char* folder : {"rgb", "depth"}) {
    fs::create_directories(dst / folder);
    for (const fs::directory_entry& entry : fs::directory_iterator(src / folder)) {
      HardLinkOrCopy(entry.path(), dst / folder / entry.path().filename());
    }
  }
  std::ifstream in(src / "frames.json");
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(in);
  const int n = doc["length"].get<int>();
  for (const char* key : {"imageTimestamp", "imageFrameID", "depthTimestamp", "depthFrameID"}) {
    const nlohmann::ordered_json original = doc[key];
    nlohmann::ordered_json cycled = nlohmann::ordered_json::array();
    for (int i = 0; i < length; ++i) cycled.push_back(original[static_cast<size_t>(i % n)]);
    doc[key] = std::move(cycled);
  }
  doc["length"] = length;
  std::ofstream(dst / "frames.json") << doc.dump();
  fs::copy_file(src / "init.txt", dst / "init.txt");
  if (fs::exists(src / "attributes.json")) fs::copy_file(src / "attributes.json", dst / "attributes.json");
  if (!with_truth) return;
  const std::string src_name = src.filename().string();
  std::ifstream truth(src / (src_name + ".txt"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(truth, line);) lines.push_back(line);
  std::ofstream out(dst / (dst.filename().string() + ".txt"));
  for (int i = 0; i < length && !lines.empty(); ++i) out << lines[static_cast<size_t>(i) % lines.size()] << "\n";
}

// Removes the annotation the window made for the sequence in `dir` (the
// .rgbdann file and its journal beside it).
void RemoveAnnotation(const fs::path& dir) {
  const std::string prefix = dir.filename().string() + ".rgbdann";
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path());
  }
}

// ---- watching the window -----------------------------------------------------

// Counts the frame view's paints; a paint is complete when the call posted
// from its Paint event has run (after the paint and the flush).
class PaintProbe : public QObject {
 public:
  explicit PaintProbe(ui::MainWindow* window) : window_(window) {
    window->frameView()->installEventFilter(this);
  }

  long started() const { return started_; }
  long completed() const { return completed_; }
  // Called with the frame index shown, after each complete paint.
  void SetListener(std::function<void(int)> listener) { listener_ = std::move(listener); }

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint) {
      const long id = ++started_;
      const int index = window_->controller()->index();
      QMetaObject::invokeMethod(
          this,
          [this, id, index] {
            completed_ = std::max(completed_, id);
            if (listener_) listener_(index);
          },
          Qt::QueuedConnection);
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  ui::MainWindow* window_;
  long started_ = 0;
  long completed_ = 0;
  std::function<void(int)> listener_;
};

// Runs the event loop until `done` or `timeout_ms`; `poll_ms` > 0 also wakes
// it that often (for conditions no event announces, as the prefetcher's).
bool WaitUntil(const std::function<bool()>& done, int timeout_ms, int poll_ms = 0) {
  QElapsedTimer elapsed;
  elapsed.start();
  QTimer wake;
  wake.setInterval(poll_ms > 0 ? poll_ms : 50);
  wake.start();
  while (!done()) {
    if (elapsed.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
  }
  return true;
}

// Lets pending events (layouts, paints) run out.
void Settle(int ms = 100) {
  QElapsedTimer elapsed;
  elapsed.start();
  WaitUntil([&] { return elapsed.elapsed() >= ms; }, ms + 1000, 10);
}

class Bench {
 public:
  Bench(const Options& options, const fs::path& work)
      : options_(options), work_(work), probe_(&window_) {}

  int Run();

 private:
  // Milliseconds from `input` until the frame view's next complete paint;
  // nullopt when none came within 5 s.
  std::optional<double> TimeToPaint(const std::function<void()>& input) {
    const long before = probe_.started();
    const auto start = Clock::now();
    input();
    handled_ms_.push_back(MsSince(start));
    if (!WaitUntil([&] { return probe_.completed() > before; }, 5000)) return std::nullopt;
    return MsSince(start);
  }
  // The part of the latencies timed since the last call spent in the input's
  // own handler (loading, tracking, the docks' updates), before any paint.
  std::string HandlerShare() {
    const Summary s = Summarize(handled_ms_);
    handled_ms_.clear();
    return s.n > 0 ? "; in the handler " + Fixed(s.median) + " ms median" : "";
  }
  tracking::FrameCache& Cache() { return window_.controller()->sequence()->Cache(); }
  bool WaitCached(int index) {
    return WaitUntil([&] { return Cache().Contains(index); }, 5000, 1);
  }
  void PressKey(Qt::Key key) { QTest::keyClick(&window_, key); }
  bool Open(const fs::path& dir, double* ms);
  int Samples(int full, int quick) const { return options_.quick ? quick : full; }

  void PrepareSequences();
  void MeasureOpen();
  void MeasureNextFrame();
  void MeasureScrub();
  void MeasureProposals();
  void MeasurePanels();
  void MeasureMemory();

  const Options options_;
  const fs::path work_;
  ui::MainWindow window_;
  PaintProbe probe_;
  Table table_;
  fs::path demo_;                      // the synthetic demo
  std::map<int, fs::path> sequences_;  // length -> sequence with ground truth
  fs::path untruthed_;                 // for proposals: init.txt only
  int demo_length_ = 150;
  bool has_gl_ = false;
  std::vector<double> handled_ms_;
};

bool Bench::Open(const fs::path& dir, double* ms) {
  QString error;
  bool ok = false;
  const std::optional<double> t = TimeToPaint(
      [&] { ok = window_.OpenSequence(QString::fromStdString(dir.string()), &error); });
  if (!ok || !t) {
    std::cerr << "gui_latency_bench: could not open " << dir << ": " << error.toStdString()
              << "\n";
    return false;
  }
  *ms = *t;
  return true;
}

void Bench::PrepareSequences() {
  demo_length_ = std::min(150, options_.frames);
  tracking::SynthSpec spec = tracking::DemoSpec();
  spec.num_frames = demo_length_;
  demo_ = work_ / "demo";
  const auto start = Clock::now();
  if (!fs::exists(demo_ / "frames.json")) tracking::WriteSynthSequence(spec, demo_);
  std::cerr << "gui_latency_bench: demo of " << demo_length_ << " frames ready in "
            << Fixed(MsSince(start) / 1000.0) << " s\n";
  sequences_[demo_length_] = demo_;
  for (int length : {1000, 10000}) {
    if (length > options_.frames) continue;
    const fs::path dir = work_ / ("cycled_" + std::to_string(length));
    MakeCycledSequence(demo_, dir, length, /*with_truth=*/true);
    sequences_[length] = dir;
  }
  untruthed_ = work_ / "no_truth";
  // Made anew each run, so the proposals start from an empty annotation.
  MakeCycledSequence(demo_, untruthed_, std::min(1000, std::max(options_.frames, demo_length_)),
                     /*with_truth=*/false);
}

void Bench::MeasureOpen() {
  const std::map<int, std::string> labels = {{150, "150"}, {1000, "1,000"}, {10000, "10,000"}};
  const int reopens = Samples(5, 1);
  for (const auto& [length, label] : labels) {
    const std::string first = "open " + label + " frames, first open";
    const std::string again = "open " + label + " frames, re-open";
    // The demo may be shorter than 150 frames (--frames).
    const int actual = length == 150 ? demo_length_ : length;
    if (!sequences_.count(actual)) {
      table_.Skip(first, "skipped (--frames " + std::to_string(options_.frames) + ")");
      table_.Skip(again, "skipped (--frames " + std::to_string(options_.frames) + ")");
      continue;
    }
    const std::string note = actual != length ? " (" + std::to_string(actual) + " frames)" : "";
    // First open: no annotation file yet (a kept --work-dir may have one), so
    // it is made from the ground truth.
    RemoveAnnotation(sequences_[actual]);
    double ms = 0;
    if (!Open(sequences_[actual], &ms)) {
      table_.Skip(first, "failed");
      table_.Skip(again, "failed");
      continue;
    }
    table_.Set(first, Row{Fixed(ms / 1000.0, 3) + " s" + note, "≤ 0.5 s", ms <= 500 ? "met" : "MISSED"});
    std::vector<double> times;
    for (int k = 0; k < reopens; ++k) {
      // Another sequence in between, so that each open replaces one.
      double other = 0;
      Open(untruthed_, &other);
      Settle(50);
      if (Open(sequences_[actual], &ms)) times.push_back(ms / 1000.0);
    }
    const Summary s = Summarize(times);
    table_.Set(again, Row{"median " + Fixed(s.median, 3) + " s, max " + Fixed(s.max, 3) + " s (n " +
                              std::to_string(s.n) + ")" + note,
                          "≤ 0.5 s", s.n > 0 && s.max <= 0.5 ? "met" : "MISSED"});
    Settle(50);
  }
}

void Bench::MeasureNextFrame() {
  // On the longest sequence: work proportional to the length would show.
  const int length = sequences_.rbegin()->first;
  const std::string on = " on " + std::to_string(length) + " frames";
  double ms = 0;
  if (!Open(sequences_[length], &ms)) return;
  ui::SequenceController* controller = window_.controller();
  // Warm: the next frame is cached (prefetched) before F is pressed.
  std::vector<double> warm;
  handled_ms_.clear();
  const int warm_samples = std::min(Samples(100, 8), length - 2);
  for (int k = 0; k < warm_samples; ++k) {
    const int next = controller->index() + 1;
    if (!WaitCached(next)) break;
    const auto t = TimeToPaint([&] { PressKey(Qt::Key_F); });
    if (!t || controller->index() != next) {
      std::cerr << "gui_latency_bench: F did not move to frame " << next << "\n";
      break;
    }
    warm.push_back(*t);
  }
  Row warm_row = LatencyRow(Summarize(warm), 16);
  warm_row.figure += on + HandlerShare();
  table_.Set("next frame (F), warm cache", warm_row);

  // Cold: jump to j + 20, then to j (the prefetcher now reads j - 1, j - 2,
  // ... first), then F to j + 1 at once; a sample counts when that Get missed
  // the cache (so the GUI thread decoded it).
  std::vector<double> cold;
  std::vector<double> cold_handled;
  int not_cold = 0;
  const int cold_samples = Samples(20, 3);
  const int stride = std::max(25, (length - 30) / std::max(1, cold_samples));
  for (int k = 0; k < cold_samples; ++k) {
    const int j = 5 + k * stride;
    if (j + 21 >= length) break;
    if (!TimeToPaint([&] { controller->SetIndex(j + 20); })) break;
    if (!TimeToPaint([&] { controller->SetIndex(j); })) break;
    const long misses = Cache().stats().misses;
    const auto t = TimeToPaint([&] { PressKey(Qt::Key_F); });
    if (!t) break;
    if (Cache().stats().misses > misses) {
      cold.push_back(*t);
      cold_handled.push_back(handled_ms_.back());
    } else {
      ++not_cold;
    }
  }
  handled_ms_ = cold_handled;
  Row row{Describe(Summarize(cold)) + on + HandlerShare(), "—", ""};
  if (not_cold > 0) row.figure += "; " + std::to_string(not_cold) + " press(es) found it prefetched";
  table_.Set("next frame (F), cold cache", row);
}

void Bench::MeasureScrub() {
  const int length = sequences_.rbegin()->first >= 1000 ? 1000 : sequences_.rbegin()->first;
  double ms = 0;
  if (!Open(sequences_[length], &ms)) return;
  Settle(300);  // the prefetcher's first window, as after any open
  auto* slider = window_.findChild<QSlider*>("frameSlider");
  std::set<int> shown;
  int paints = 0;
  probe_.SetListener([&](int index) {
    ++paints;
    shown.insert(index);
  });
  // The heartbeat: the longest gap between its ticks is the longest time the
  // GUI thread did not get back to its event loop.
  double longest_gap = 0;
  double longest_gap_cpu = 0;  // the GUI thread's CPU time in that gap
  int gaps_over_16 = 0;
  auto last_beat = Clock::now();
  double last_cpu = ThreadCpuMs();
  QTimer heartbeat;
  heartbeat.setTimerType(Qt::PreciseTimer);
  heartbeat.setInterval(1);
  QObject::connect(&heartbeat, &QTimer::timeout, [&] {
    const auto now = Clock::now();
    const double gap = std::chrono::duration<double, std::milli>(now - last_beat).count();
    const double cpu = ThreadCpuMs();
    if (gap > longest_gap) {
      longest_gap = gap;
      longest_gap_cpu = cpu - last_cpu;
    }
    if (gap > 16) ++gaps_over_16;
    last_beat = now;
    last_cpu = cpu;
  });
  // The hand: the slider follows the mouse, whose moves come every
  // mouse_interval_ms; while the GUI thread is busy they are coalesced into
  // the latest position (as X motion compression does), which a timer on the
  // GUI thread reproduces.
  QTimer mouse;
  mouse.setTimerType(Qt::PreciseTimer);
  mouse.setInterval(options_.mouse_interval_ms);
  const int last = length - 1;
  bool released = false;
  auto gesture_start = Clock::now();
  int moves = 0;
  QObject::connect(&mouse, &QTimer::timeout, [&] {
    const double f = std::min(1.0, MsSince(gesture_start) / options_.scrub_ms);
    const int position = static_cast<int>(f * last + 0.5);
    if (position != slider->sliderPosition()) {
      ++moves;
      slider->setSliderPosition(position);
    }
    if (position == last) {
      mouse.stop();
      slider->setSliderDown(false);
      released = true;
    }
  });
  slider->setSliderDown(true);  // the press on the handle
  gesture_start = Clock::now();
  last_beat = gesture_start;
  last_cpu = ThreadCpuMs();
  heartbeat.start();
  mouse.start();
  const bool done = WaitUntil(
      [&] { return released && window_.controller()->index() == last && shown.count(last); },
      options_.scrub_ms + 30000);
  const double total_ms = MsSince(gesture_start);
  heartbeat.stop();
  probe_.SetListener({});
  if (!done) std::cerr << "gui_latency_bench: the scrub did not reach the last frame\n";
  const int skipped = length - static_cast<int>(shown.size());
  table_.Set("scrub slider: frames shown per second",
             Row{Fixed(paints * 1000.0 / total_ms) + " (" + std::to_string(paints) + " paints in " +
                     Fixed(total_ms / 1000.0, 2) + " s; " + std::to_string(length) + " frames in " +
                     Fixed(options_.scrub_ms / 1000.0, 1) + " s, " + std::to_string(moves) +
                     " slider moves)",
                 "—", ""});
  table_.Set("scrub slider: frames skipped",
             Row{std::to_string(skipped) + " of " + std::to_string(length) +
                     " never painted (expected: the hand moves ~" +
                     Fixed(length * static_cast<double>(options_.mouse_interval_ms) / options_.scrub_ms, 1) +
                     " frames a mouse event)",
                 "—", ""});
  table_.Set("scrub slider: longest GUI-thread stall",
             Row{Fixed(longest_gap) + " ms, the GUI thread on a CPU " + Fixed(longest_gap_cpu) +
                     " ms of it (" + std::to_string(gaps_over_16) + " gaps > 16 ms)",
                 "≤ 16 ms (never blocks)", longest_gap <= 16 ? "met" : "MISSED"});
}

void Bench::MeasureProposals() {
  double ms = 0;
  if (!Open(untruthed_, &ms)) return;
  ui::AnnotationController* annotation = window_.annotation();
  auto* rgbdocc = window_.findChild<QAction*>("proposer_rgbdocc");
  if (rgbdocc) rgbdocc->trigger();
  const auto& info = window_.controller()->sequence()->Info();
  if (!info.init_box || annotation->trackerName() != "rgbdocc") {
    table_.Skip("first proposal (RGBDOcc init + update)", "failed: no init box or no RGBDOcc");
    return;
  }
  // The person draws the first box (as a drag would: one manual edit).
  annotation->SetBox(*info.init_box);
  const auto is_proposal = [&] {
    const annotation::FrameAnnotation* current = annotation->Current();
    return current && current->provenance == annotation::Provenance::kUnreviewedProposal;
  };
  ui::SequenceController* controller = window_.controller();
  std::vector<double> propose, accept, cycle, propose_handled;
  std::optional<double> first;
  int no_box = 0;
  const int steps = std::min(Samples(60, 6), controller->length() - 2);
  for (int k = 0; k < steps; ++k) {
    double enter_ms = 0;
    if (is_proposal()) {
      const auto t = TimeToPaint([&] { PressKey(Qt::Key_Return); });
      if (!t || is_proposal()) {
        std::cerr << "gui_latency_bench: Enter did not accept the proposal\n";
        break;
      }
      enter_ms = *t;
      accept.push_back(enter_ms);
    }
    const int next = controller->index() + 1;
    if (!WaitCached(next)) break;
    handled_ms_.clear();
    const auto t = TimeToPaint([&] { PressKey(Qt::Key_F); });
    if (k > 0) propose_handled.push_back(handled_ms_.back());
    if (!t || controller->index() != next || !is_proposal()) {
      std::cerr << "gui_latency_bench: F gave no proposal on frame " << next + 1 << "\n";
      break;
    }
    if (!annotation->Current()->box) ++no_box;
    if (k == 0) {
      first = *t;  // the tracker starts: Init on the drawn box, then Update
      continue;
    }
    propose.push_back(*t);
    if (enter_ms > 0) cycle.push_back(enter_ms + *t);
  }
  table_.Set("first proposal (RGBDOcc init + update)",
             first ? Row{Fixed(*first) + " ms", "—", ""} : Row{"no sample", "—", ""});
  handled_ms_ = propose_handled;
  Row row = LatencyRow(Summarize(propose), 33);
  row.figure += HandlerShare();
  if (no_box > 0) row.figure += "; " + std::to_string(no_box) + " proposal(s) without a box";
  table_.Set("next frame (F) with RGBDOcc proposal", row);
  handled_ms_.clear();
  // No goal of its own: the goals are the next frame's (16 ms, 33 ms with a
  // proposal), and Enter does not move the frame.
  table_.Set("Enter (accept proposal)", Row{Describe(Summarize(accept)), "—", ""});
  table_.Set("Enter + F to next proposal painted",
             Row{Describe(Summarize(cycle)) + " (machine time of both keys)", "—", ""});
}

void Bench::MeasurePanels() {
  const int length = sequences_.rbegin()->first >= 1000 ? 1000 : sequences_.rbegin()->first;
  double ms = 0;
  if (!Open(sequences_[length], &ms)) return;
  ui::SequenceController* controller = window_.controller();
  auto* depth_dock = window_.findChild<QDockWidget*>("depthDock");
  auto* cloud_dock = window_.findChild<QDockWidget*>("pointCloudDock");
  const int samples = Samples(40, 5);
  const auto step_warm = [&](int count) {
    handled_ms_.clear();
    std::vector<double> times;
    for (int k = 0; k < count && controller->index() + 1 < controller->length(); ++k) {
      const int next = controller->index() + 1;
      if (!WaitCached(next)) break;
      if (const auto t = TimeToPaint([&] { PressKey(Qt::Key_F); })) times.push_back(*t);
    }
    Row row = LatencyRow(Summarize(times), 16);
    row.figure += HandlerShare();
    return row;
  };
  // The frame's box: the annotation made from the ground truth.
  const auto current_box = [&]() -> std::optional<tracking::Box> {
    const annotation::FrameAnnotation* current = window_.annotation()->Current();
    return current ? current->box : std::nullopt;
  };

  depth_dock->hide();
  cloud_dock->hide();
  Settle();
  {
    Row row = step_warm(samples);
    std::vector<double> repaint;
    for (int k = 0; k < samples; ++k) {
      const auto start = Clock::now();
      window_.frameView()->repaint();
      repaint.push_back(MsSince(start));
    }
    row.figure += "; the frame view's repaint alone " + Fixed(Summarize(repaint).median) + " ms";
    table_.Set("F warm, depth dock and 3D hidden", row);
  }

  depth_dock->show();
  depth_dock->raise();
  Settle();
  table_.Set("F warm, depth dock shown", step_warm(samples));
  {
    std::vector<double> times, compute;
    ui::DepthHistogramPanel* panel = window_.depthPanel();
    for (int k = 0; k < samples; ++k) {
      const auto start = Clock::now();
      panel->SetInput(controller->frame(), current_box());
      compute.push_back(MsSince(start));
      panel->repaint();
      times.push_back(MsSince(start));
    }
    Row row{Describe(Summarize(times)), "—", ""};
    row.figure += " (SetInput " + Fixed(Summarize(compute).median) +
                  " ms median: histogram, fits, chart series; then the chart's repaint" +
                  (panel->isVisible() ? "" : "; NOT VISIBLE") + ")";
    table_.Set("depth dock update per frame", row);
  }

  if (!has_gl_) {
    const std::string why = "skipped: the 3D view needs OpenGL (platform " +
                            QGuiApplication::platformName().toStdString() +
                            "); run under xvfb-run -a";
    table_.Skip("F warm, 3D view shown", why);
    table_.Skip("3D view update per frame", why);
    return;
  }
  // As View > 3D View does: the tab beside the depth panel comes to the front.
  QAction* show_3d = cloud_dock->toggleViewAction();
  if (!cloud_dock->isVisible()) show_3d->trigger();
  Settle(300);
  table_.Set("F warm, 3D view shown", step_warm(samples));
  {
    std::vector<double> times, build, upload;
    ui::PointCloudView* cloud = window_.pointCloudView();
    for (int k = 0; k < samples; ++k) {
      const auto start = Clock::now();
      cloud->SetInput(controller->frame(), current_box());
      times.push_back(MsSince(start));
      build.push_back(cloud->lastBuildMs());
      upload.push_back(cloud->lastUploadMs());
    }
    const Summary s = Summarize(times);
    Row row{Describe(s), "—", ""};
    row.figure += " (SetInput with its VTK render; cloud " + Fixed(Summarize(build).median) +
                  " + upload " + Fixed(Summarize(upload).median) + " ms; " +
                  std::to_string(cloud->pointCount()) + " points)";
    table_.Set("3D view update per frame", row);
  }
  show_3d->trigger();  // closed again
  Settle();
}

void Bench::MeasureMemory() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  std::string figure = Fixed(mib, 0) + " MiB";
  if (window_.controller()->IsOpen()) {
    figure += " (frame cache now " +
              Fixed(static_cast<double>(Cache().BytesUsed()) / (1 << 20), 0) + " MiB of its 512)";
  }
  table_.Set("peak memory (ru_maxrss)", Row{figure, "—", ""});
}

int Bench::Run() {
  has_gl_ = QGuiApplication::platformName() == QLatin1String("xcb") ||
            QGuiApplication::platformName() == QLatin1String("wayland");
  window_.annotation()->SetRecoveryPrompt([](const annotation::Recovery&) { return true; });
  window_.show();
  if (!QTest::qWaitForWindowExposed(&window_)) {
    std::cerr << "gui_latency_bench: the window was never exposed\n";
    return 1;
  }
  window_.activateWindow();
  // The keys reach the window's shortcuts only while it is active.
  if (!QTest::qWaitForWindowActive(&window_)) {
    std::cerr << "gui_latency_bench: the window did not become active; key presses may be lost\n";
  }
  PrepareSequences();
  std::cout << "gui_latency_bench: platform " << QGuiApplication::platformName().toStdString()
            << ", window " << window_.width() << "x" << window_.height() << ", longest sequence "
            << sequences_.rbegin()->first << " frames" << (options_.quick ? ", quick" : "")
            << std::endl;
  const std::vector<std::pair<std::string, void (Bench::*)()>> parts = {
      {"open", &Bench::MeasureOpen},
      {"next", &Bench::MeasureNextFrame},
      {"scrub", &Bench::MeasureScrub},
      {"proposals", &Bench::MeasureProposals},
      {"panels", &Bench::MeasurePanels}};
  for (const auto& [name, measure] : parts) {
    if (options_.only.empty() || options_.only.count(name)) (this->*measure)();
  }
  for (const std::string& row : RowNames()) {
    if (!table_.Has(row)) table_.Skip(row, "skipped (--only)");
  }
  MeasureMemory();
  return table_.Print(std::cout) ? 0 : 1;
}

int Usage(const char* message) {
  std::cerr << "gui_latency_bench: " << message << "\n"
            << "usage: gui_latency_bench [--frames N] [--quick] [--scrub-ms MS] "
               "[--work-dir DIR] [--only PARTS] [--list-rows]\n"
               "  --frames N     longest sequence to open (150, 1000 or 10000; default 10000;\n"
               "                 below 150 the demo itself is shortened)\n"
               "  --quick        a few samples a row (the smoke test)\n"
               "  --scrub-ms MS  how long the drag across the slider takes (default 2000)\n"
               "  --work-dir DIR keep the sequences there (default: a temporary folder)\n"
               "  --only PARTS   run only these of open,next,scrub,proposals,panels\n"
               "  --list-rows    print the rows' names and exit\n"
               "Run it under xvfb-run -a (or on a desktop) to measure the 3D view.\n";
  return 2;
}

}  // namespace
}  // namespace rgbd::bench

int main(int argc, char** argv) {
  using rgbd::bench::Options;
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "--quick") {
      options.quick = true;
    } else if (arg == "--list-rows") {
      for (const std::string& name : rgbd::bench::RowNames()) std::cout << name << "\n";
      return 0;
    } else if (arg == "--frames" || arg == "--scrub-ms" || arg == "--work-dir" ||
               arg == "--only") {
      const char* v = value();
      if (!v) return rgbd::bench::Usage(("missing value of " + arg).c_str());
      if (arg == "--work-dir") {
        options.work_dir = v;
        continue;
      }
      if (arg == "--only") {
        std::stringstream parts(v);
        for (std::string part; std::getline(parts, part, ',');) options.only.insert(part);
        continue;
      }
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (*end != '\0' || n < 1 || n > 200000) return rgbd::bench::Usage(("bad value of " + arg).c_str());
      (arg == "--frames" ? options.frames : options.scrub_ms) = static_cast<int>(n);
    } else {
      return rgbd::bench::Usage(("unknown argument " + arg).c_str());
    }
  }
  if (options.frames < 2) return rgbd::bench::Usage("--frames must be at least 2");
  const bool have_display = !qEnvironmentVariableIsEmpty("DISPLAY") ||
                            !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  if (!have_display && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    // Runs all the same; the 3D rows say why they have no figure.
    std::cerr << "gui_latency_bench: no display; running offscreen, without the 3D view "
                 "(run under xvfb-run -a to measure it)\n";
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QTemporaryDir temp;
  const std::filesystem::path work =
      options.work_dir.empty() ? std::filesystem::path(temp.path().toStdString())
                               : std::filesystem::path(options.work_dir);
  std::filesystem::create_directories(work / "settings");
  // The user's data folder and settings stay untouched.
  qputenv("XDG_DATA_HOME", (work / "data").string().c_str());
  rgbd::ui::SetDefaultSurfaceFormatFor3d();  // before the QApplication, as VTK requires
  QApplication application(argc, argv);
  QApplication::setOrganizationName("rgbdtrack-bench");
  QApplication::setApplicationName("rgbdtrack-bench");
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                     QString::fromStdString((work / "settings").string()));
  rgbd::ui::InitResources();
  rgbd::bench::Bench bench(options, work);
  return bench.Run();
}
