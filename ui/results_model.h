#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <QStringList>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/eval/evaluation.h"
#include "tracking/eval/failure_spans.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::ui {

// One tracker's results over the open sequence, with where it fails.
struct LoadedResults {
  QString name;
  // The results file; empty for a run from the GUI that was not saved.
  QString file;
  QColor color;
  bool visible = true;
  std::vector<tracking::TrackResult> results;
  // Against the sequence's ground truth (tracking::AnalyseFailures).
  tracking::FailureAnalysis analysis;
};

// The tracker results loaded over the open sequence, for the failure
// inspector. Each gets a colour of a fixed palette of distinct colours (none
// of them the ground truth's green nor the annotation's yellow and magenta).
class ResultsModel : public QObject {
  Q_OBJECT

 public:
  explicit ResultsModel(QObject* parent = nullptr);

  // The ground truth of the open sequence and its name; unloads every result
  // (they belong to the previous sequence).
  void SetSequence(const QString& name, std::vector<tracking::MaybeBox> truth);
  const QString& sequenceName() const { return sequence_name_; }
  const std::vector<tracking::MaybeBox>& truth() const { return truth_; }
  // Re-classifies every loaded result. Throws std::invalid_argument when
  // options.Check() fails.
  void SetOptions(const tracking::EvaluationOptions& options);
  const tracking::EvaluationOptions& options() const { return options_; }

  // Reads a PTB results file as `eval` does (tracking::ReadTrackerResults:
  // the confidence from its 6th column or a sibling <seq>.conf). On failure
  // returns false with the reader's message (naming the file and line) in
  // `error`, and changes nothing.
  bool Load(const QString& file, QString* error);
  // Adds results under `name`; results of the same file (or, without a
  // file, of the same name and no file) are replaced, keeping their colour.
  // Another entry of the same name gets a suffix (" 2", " 3", ...). Returns
  // the index.
  int Add(const QString& name, std::vector<tracking::TrackResult> results,
          const QString& file = {});
  void Remove(int index);
  void Clear();
  void SetVisible(int index, bool visible);

  int size() const { return static_cast<int>(entries_.size()); }
  bool empty() const { return entries_.empty(); }
  const LoadedResults& at(int index) const { return entries_.at(index); }
  int IndexOf(const QString& name) const;
  QStringList names() const;

  // The tracker of a results file: `<tracker>_<seq>.txt` gives <tracker>;
  // RESDIR/<tracker>/<seq>.txt (DESIGN.md section 8) gives the folder's name;
  // otherwise the file's base name.
  static QString TrackerNameFromFile(const QString& file, const QString& sequence);
  // The palette, in the order colours are handed out.
  static const std::vector<QColor>& Palette();

 signals:
  // Results were loaded, replaced, removed, shown or hidden, or re-analysed.
  void changed();

 private:
  QColor UnusedColor() const;
  tracking::FailureAnalysis Analyse(const std::vector<tracking::TrackResult>& results,
                                    const QString& name) const;

  QString sequence_name_;
  std::vector<tracking::MaybeBox> truth_;
  tracking::EvaluationOptions options_;
  std::vector<LoadedResults> entries_;
};

}  // namespace rgbd::ui
