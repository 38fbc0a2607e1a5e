#pragma once

#include <QHash>
#include <QObject>
#include <QString>
#include <QUrl>
#include <functional>
#include <memory>

class QMainWindow;
class QMenu;

namespace rgbd::ui {

class FailureInspector;
class JobRunner;
class SequenceController;

// Tracker ▸ Benchmark… (issue 16): runs tracking::EvalJob, as `rgbdtrack
// eval` does, on the JobRunner, writes the HTML report (WriteHtmlReport) and
// opens its index.html; then the Failures dock links each tracker to its
// section. Either a dataset folder and a results folder RESDIR/<tracker>/
// <seq>.txt, or (no dataset given) the results loaded over the open sequence,
// staged off the GUI thread as a one-sequence dataset
// (tracking::StageSequenceEvaluation).
class BenchmarkRunner : public QObject {
  Q_OBJECT

 public:
  // Opens a URL; QDesktopServices::openUrl unless a test sets another.
  using UrlOpener = std::function<bool(const QUrl& url)>;

  struct Request {
    // Empty: the loaded results on the open sequence.
    QString dataset_dir;
    QString results_dir;
    // Where index.html goes; empty: DefaultReportDir().
    QString report_dir;
    // Read the dataset's sequence folders that are symlinks to folders
    // outside it (tracking::DatasetOptions::follow_links); refused otherwise.
    bool follow_links = false;
  };

  BenchmarkRunner(SequenceController* sequence,
                  FailureInspector* inspector,
                  JobRunner* jobs,
                  QMainWindow* window);

  // Tracker ▸ Benchmark….
  void BuildActions(QMenu* tracker);

  void SetUrlOpener(UrlOpener opener) { opener_ = std::move(opener); }
  // Opens `url` with the opener, saying so in the log; false (with a
  // message) when it fails.
  bool OpenUrl(const QUrl& url);

  // Starts the evaluation; false (with failed()) when it cannot start: no
  // results loaded (and no dataset), a missing folder, another job running.
  // Bad input found by the job (a malformed results file, an unreadable
  // dataset) comes as failed() naming the file; a sequence linked from
  // outside the dataset (without follow_links) says how to allow it.
  bool Start(const Request& request);

  // What the dialog proposes: the open sequence's parent when it holds a
  // manifest; RESDIR when a loaded results file is RESDIR/<tracker>/<seq>.txt
  // (both empty otherwise, which evaluates the loaded results).
  Request SuggestedRequest() const;
  QString DefaultReportDir() const;
  // The index.html of the last report written; empty before.
  const QString& reportIndex() const { return report_index_; }
  // The report's plots are being drawn (between events, after the job).
  bool writing() const { return writing_; }

 signals:
  void jobStarted(const QString& text);
  void failed(const QString& title, const QString& message);
  void message(const QString& text);
  // index.html was written (before it is opened).
  void reportWritten(const QString& index_html);

 private:
  struct Writing;
  void ShowDialog();
  // Draws the next plot of the report and comes back for the next one on
  // the next turn of the event loop, so that the window stays live; the
  // last step writes index.html and opens it.
  void WriteNextStep(const std::shared_ptr<Writing>& writing);

  SequenceController* sequence_;
  FailureInspector* inspector_;
  JobRunner* jobs_;
  QMainWindow* window_;
  UrlOpener opener_;
  QString report_index_;
  bool writing_ = false;
};

}  // namespace rgbd::ui
