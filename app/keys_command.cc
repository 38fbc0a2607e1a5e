// rgbdtrack keys [--markdown] [--update FILE]: the annotator's keyboard
// shortcuts with their default keys, read from the key map of a real main
// window (never shown), so the list cannot drift from the window.
// docs/guide.md's key table is this output (tests/app/keys_command_test.cc).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"

#ifdef RGBD_WITH_GUI
#include <QApplication>
#include <QByteArray>
#include <QKeySequence>
#include <QString>

#include "ui/key_map.h"
#include "ui/main_window.h"
#endif

namespace rgbd::app {
namespace {

struct KeysOptions {
  bool markdown = false;
  std::string update;  // a Markdown file whose table between the markers is rewritten
};

#ifdef RGBD_WITH_GUI
// The lines in a Markdown file between which --update writes the table.
constexpr char kBeginMarker[] = "<!-- keys:begin -->";
constexpr char kEndMarker[] = "<!-- keys:end -->";

// What each action does, by its id in the key map (its settings key is
// keys/<id>). The key map knows an action's menu, text and keys but not
// this; an action with a key and no line here, or a line for no action,
// fails the command, so a new key cannot reach the guide undescribed.
const std::map<std::string, std::string>& Descriptions() {
  static const std::map<std::string, std::string> kDescriptions = {
      {"file.open_sequence", "Open a sequence folder (PTB, TUM RGB-D or VOT-RGBD)."},
      {"file.save_annotation", "Save the annotation as `<seq>.rgbdann`, atomically."},
      {"file.load_results",
       "Load PTB results files (several at once) to inspect the trackers' failures."},
      {"file.quit", "Close the window, saving the annotation if it changed."},
      {"edit.undo", "Undo the last edit (every edit is one step)."},
      {"edit.redo", "Redo the last undone edit."},
      {"annotate.fully_occluded_no_box", "Mark the frame fully occluded: no box."},
      {"annotate.out_of_view_no_box", "Mark the target out of view: no box."},
      {"annotate.partly_occluded", "Toggle partly occluded on a frame with a box."},
      {"annotate.keyframe", "Toggle the frame's keyframe mark."},
      {"annotate.clear_frame", "Make the frame not annotated."},
      {"annotate.tighten_to_depth",
       "Fit the box to the region near it at the target's depth, leaving out plane rows "
       "and the ground."},
      {"annotate.accept_proposal", "Accept the tracker's proposal on this frame."},
      {"annotate.track_forward",
       "Track forward until the confidence falls below 0.3, the target is lost or a "
       "confirmed frame is reached."},
      {"annotate.interpolate_between_keyframes",
       "Interpolate the boxes between the keyframes around the frame (one undo step)."},
      {"annotate.nudge_left", "Move the box 1 pixel left."},
      {"annotate.nudge_right", "Move the box 1 pixel right."},
      {"annotate.nudge_up", "Move the box 1 pixel up."},
      {"annotate.nudge_down", "Move the box 1 pixel down."},
      {"annotate.nudge_left_10", "Move the box 10 pixels left."},
      {"annotate.nudge_right_10", "Move the box 10 pixels right."},
      {"annotate.nudge_up_10", "Move the box 10 pixels up."},
      {"annotate.nudge_down_10", "Move the box 10 pixels down."},
      {"reviewGroundTruthAction",
       "Run the ground-truth checks; their flags go to the Review dock."},
      {"projectAction",
       "Project a static object's keyframe boxes into every frame with the camera's poses "
       "(unreviewed proposals, one undo step); its flags go to the Review dock."},
      {"view.colour", "Show the colour image."},
      {"view.depth", "Show the depth image."},
      {"view.blend", "Show colour and depth blended."},
      {"view.side_by_side", "Show colour and depth side by side."},
      {"view.zoom_to_fit", "Fit the frame into the view."},
      {"compareTrackersAction",
       "Split the view in two or join it: the inspected tracker left, the \"Compare "
       "with\" one right."},
      {"view.log", "Show or hide the Log dock."},
      {"view.3d_view", "Show or hide the 3D view (a tab beside the depth panel)."},
      {"navigate.next_frame",
       "Next frame, where the tracker proposes a box unless it is confirmed (hold to "
       "play)."},
      {"navigate.previous_frame", "Previous frame (hold to play backwards)."},
      {"navigate.forward_10_frames", "Ten frames forward."},
      {"navigate.back_10_frames", "Ten frames back."},
      {"navigate.first_frame", "First frame."},
      {"navigate.last_frame", "Last frame."},
      {"navigate.play_pause", "Play or pause the sequence."},
      {"navigate.next_unreviewed_frame",
       "Next frame not confirmed: not annotated, proposed or interpolated."},
      {"navigate.previous_unreviewed_frame", "Previous frame not confirmed."},
      {"navigate.next_flagged_frame", "Next frame with an open review flag."},
      {"navigate.previous_flagged_frame", "Previous frame with an open review flag."},
      {"navigate.next_keyframe", "Next keyframe."},
      {"navigate.previous_keyframe", "Previous keyframe."},
      {"nextFailureAction",
       "Start of the next failure span of the inspected tracker and failure type."},
      {"previousFailureAction", "Start of the previous failure span."},
      {"navigate.cycle_failure_type_all_i_ii_iii",
       "Cycle the failure type the jumps look for: All, I, II, III."},
      {"navigate.cycle_inspected_tracker",
       "Cycle the tracker whose failures are inspected."},
      {"tracker.run_tracker",
       "Run a tracker over the open sequence from its init box and show its results."},
      {"benchmarkAction",
       "Evaluate the loaded results (or a dataset and results folder) as `eval` does and "
       "open the HTML report."},
      {"settings.keyboard_shortcuts", "Remap the keys."},
      {"help.keyboard_shortcuts", "List every key, as remapped."},
  };
  return kDescriptions;
}

struct KeyRow {
  std::string id;
  std::string title;  // "Navigate ▸ Next Frame"
  std::vector<std::string> keys;
  std::string description;
};

// PortableText: the same on every platform, as the settings store them.
std::vector<KeyRow> ReadKeyMap() {
  // No display needed: the window is built, never shown. Qt's own arguments
  // stay out of it (CLI11 has parsed ours).
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int qt_argc = 1;
  char name[] = "rgbdtrack";
  char* qt_argv[] = {name, nullptr};
  QApplication application(qt_argc, qt_argv);
  const ui::MainWindow window;
  std::vector<KeyRow> rows;
  for (const ui::KeyMap::Entry& entry : window.keyMap()->entries()) {
    KeyRow row;
    row.id = entry.id.toStdString();
    row.title = ui::KeyMap::Title(entry).toStdString();
    for (const QKeySequence& key : entry.defaults) {
      row.keys.push_back(key.toString(QKeySequence::PortableText).toStdString());
    }
    const auto found = Descriptions().find(row.id);
    if (found != Descriptions().end()) row.description = found->second;
    rows.push_back(row);
  }
  return rows;
}

// `text` as a Markdown code span inside a table cell.
std::string CodeCell(const std::string& text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  const bool tick = cell.find('`') != std::string::npos;
  return tick ? "`` " + cell + " ``" : "`" + cell + "`";
}

std::string Markdown(const std::vector<KeyRow>& rows) {
  std::ostringstream out;
  out << "| Action | Default key | What it does |\n|---|---|---|\n";
  for (const KeyRow& row : rows) {
    std::string keys;
    for (const std::string& key : row.keys)
      keys += (keys.empty() ? "" : ", ") + CodeCell(key);
    out << "| " << row.title << " | " << keys << " | " << row.description << " |\n";
  }
  return out.str();
}

std::string PlainText(const std::vector<KeyRow>& rows) {
  std::ostringstream out;
  for (const KeyRow& row : rows) {
    std::string keys;
    for (const std::string& key : row.keys) keys += (keys.empty() ? "" : ", ") + key;
    // Padded by characters, not bytes (the menu arrow is three bytes).
    out << QString::fromStdString(row.title).leftJustified(44).toStdString() << " "
        << QString::fromStdString(keys).leftJustified(16).toStdString() << " keys/"
        << row.id << "\n";
  }
  return out.str();
}

// Rewrites the lines between the markers of `file` with `table`; false
// (saying why) when the markers are missing or out of order.
bool UpdateFile(const std::string& file, const std::string& table) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::cerr << "rgbdtrack keys: cannot read " << file << "\n";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t begin = text.find(kBeginMarker);
  const std::size_t end = text.find(kEndMarker);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    std::cerr << "rgbdtrack keys: " << file << " has no " << kBeginMarker
              << " line followed by a " << kEndMarker << " line\n";
    return false;
  }
  const std::size_t body = text.find('\n', begin);
  if (body == std::string::npos || body > end) {
    std::cerr << "rgbdtrack keys: " << file << ": " << kBeginMarker
              << " must be on its own line\n";
    return false;
  }
  const std::string updated = text.substr(0, body + 1) + table + text.substr(end);
  // Written beside it, then renamed: the file is never half written.
  const std::string temporary = file + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << updated;
    if (!out.flush()) {
      std::cerr << "rgbdtrack keys: cannot write " << temporary << "\n";
      return false;
    }
  }
  std::filesystem::rename(temporary, file);
  return true;
}
#endif

int RunKeys(const KeysOptions& options) {
#ifdef RGBD_WITH_GUI
  const std::vector<KeyRow> rows = ReadKeyMap();
  std::vector<std::string> undescribed;
  for (const KeyRow& row : rows) {
    if (row.description.empty()) undescribed.push_back(row.id);
  }
  std::vector<std::string> unknown;
  for (const auto& [id, description] : Descriptions()) {
    const bool known = std::any_of(
        rows.begin(), rows.end(), [&id = id](const KeyRow& row) { return row.id == id; });
    if (!known) unknown.push_back(id);
  }
  if (!undescribed.empty() || !unknown.empty()) {
    std::cerr << "rgbdtrack keys: Descriptions() in app/keys_command.cc is out of date:";
    for (const std::string& id : undescribed)
      std::cerr << "\n  no description for " << id;
    for (const std::string& id : unknown)
      std::cerr << "\n  a description for no action: " << id;
    std::cerr << "\n";
    return 1;
  }
  if (!options.update.empty()) {
    if (!UpdateFile(options.update, Markdown(rows))) return 1;
    std::cout << "wrote " << rows.size() << " keys into " << options.update << "\n";
    return 0;
  }
  std::cout << (options.markdown ? Markdown(rows) : PlainText(rows));
  return 0;
#else
  (void)options;
  std::cerr << "rgbdtrack keys: this build has no GUI (built with RGBD_BUILD_GUI=OFF)\n";
  return 2;
#endif
}

}  // namespace

void RegisterKeysCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<KeysOptions>();
  CLI::App* sub = app.add_subcommand(
      "keys", "List the annotator's keyboard shortcuts with their default keys");
  sub->add_flag("--markdown", options->markdown, "As a Markdown table (docs/guide.md's)");
  sub->add_option(
         "--update",
         options->update,
         "Rewrite the table between the <!-- keys:begin --> and <!-- keys:end --> "
         "lines of this Markdown file")
      ->check(CLI::ExistingFile);
  sub->callback([&action, options] { action = [options] { return RunKeys(*options); }; });
}

}  // namespace rgbd::app
