#include "ui/benchmark_runner.h"

#include <QAction>
#include <QCheckBox>
#include <QDesktopServices>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tracking/core/logging.h"
#include "tracking/eval/eval_job.h"
#include "tracking/eval/eval_staging.h"
#include "tracking/io/sequence.h"
#include "ui/failure_inspector.h"
#include "ui/form_dialog.h"
#include "ui/html_report.h"
#include "ui/job_runner.h"
#include "ui/results_model.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

bool HasManifest(const QDir& dir) {
  for (const char* name : {"manifest.json", "manifest.csv", "list.txt"}) {
    if (QFileInfo(dir.filePath(name)).isFile()) return true;
  }
  return false;
}

// What the job hands back to the GUI thread.
struct Outcome {
  std::optional<tracking::EvalReport> report;
  // The loaded results' names and the folder names they were staged under.
  std::vector<std::pair<QString, std::string>> staged;
};

}  // namespace

struct BenchmarkRunner::Writing {
  tracking::EvalReport report;
  std::unique_ptr<HtmlReportWriter> writer;  // refers to `report`
  std::vector<std::pair<QString, std::string>> staged;
  QString report_dir;
};

BenchmarkRunner::BenchmarkRunner(SequenceController* sequence,
                                 FailureInspector* inspector,
                                 JobRunner* jobs,
                                 QMainWindow* window)
    : QObject(window),
      sequence_(sequence),
      inspector_(inspector),
      jobs_(jobs),
      window_(window),
      opener_([](const QUrl& url) { return QDesktopServices::openUrl(url); }) {}

void BenchmarkRunner::BuildActions(QMenu* tracker) {
  QAction* benchmark =
      tracker->addAction(tr("&Benchmark…"), this, &BenchmarkRunner::ShowDialog);
  benchmark->setObjectName("benchmarkAction");
  benchmark->setShortcut(QKeySequence("Ctrl+B"));
}

bool BenchmarkRunner::OpenUrl(const QUrl& url) {
  tracking::LogInfo("benchmark: opening " + url.toString().toStdString());
  if (opener_ && opener_(url)) return true;
  emit failed(
      tr("Benchmark"),
      tr("Could not open %1 (no browser?); open it by hand.").arg(url.toString()));
  return false;
}

BenchmarkRunner::Request BenchmarkRunner::SuggestedRequest() const {
  Request request;
  if (sequence_->IsOpen()) {
    QDir parent(sequence_->directory());
    if (parent.cdUp() && HasManifest(parent)) request.dataset_dir = parent.absolutePath();
  }
  // RESDIR/<tracker>/<seq>.txt: the folder two up from a loaded file.
  const ResultsModel* model = inspector_->model();
  for (int i = 0; i < model->size() && request.results_dir.isEmpty(); ++i) {
    const QFileInfo file(model->at(i).file);
    if (model->at(i).file.isEmpty() || file.completeBaseName() != model->sequenceName())
      continue;
    QDir resdir = file.absoluteDir();
    if (resdir.cdUp()) request.results_dir = resdir.absolutePath();
  }
  // A dataset without results (or results without a dataset) is not a
  // benchmark: the loaded results are, then.
  if (request.dataset_dir.isEmpty() || request.results_dir.isEmpty()) {
    request.dataset_dir.clear();
    request.results_dir.clear();
  }
  request.report_dir = DefaultReportDir();
  return request;
}

QString BenchmarkRunner::DefaultReportDir() const {
  const QString name = sequence_->IsOpen()
                           ? QString::fromStdString(sequence_->sequence()->Info().name)
                           : QStringLiteral("dataset");
  return QDir(QStandardPaths::writableLocation(QStandardPaths::TempLocation))
      .filePath("rgbdtrack-report-" + name);
}

bool BenchmarkRunner::Start(const Request& request) {
  const QString title = tr("Benchmark");
  if (writing_) {
    emit failed(title, tr("The last benchmark report is still being written."));
    return false;
  }
  const bool dataset_mode = !request.dataset_dir.isEmpty();
  if (dataset_mode) {
    if (request.results_dir.isEmpty()) {
      emit failed(title,
                  tr("Choose the results folder (RESDIR/<tracker>/<seq>.txt) for the "
                     "dataset %1.")
                      .arg(request.dataset_dir));
      return false;
    }
    for (const QString& dir : {request.dataset_dir, request.results_dir}) {
      if (!QFileInfo(dir).isDir()) {
        emit failed(title, tr("%1: no such folder.").arg(dir));
        return false;
      }
    }
  } else {
    if (!sequence_->IsOpen()) {
      emit failed(title,
                  tr("Open a sequence and load its results first, or choose a dataset "
                     "and a results folder."));
      return false;
    }
    if (inspector_->model()->empty()) {
      emit failed(title,
                  tr("No results loaded: File ▸ Load Results… or Tracker ▸ Run "
                     "Tracker…, or choose a dataset and a results folder."));
      return false;
    }
    if (inspector_->model()->truth().empty()) {
      emit failed(title,
                  tr("%1 has no ground truth to evaluate the results against.")
                      .arg(sequence_->directory()));
      return false;
    }
  }
  const QString report_dir =
      QFileInfo(request.report_dir.isEmpty() ? DefaultReportDir() : request.report_dir)
          .absoluteFilePath();

  tracking::EvalJobOptions options;
  options.evaluation = inspector_->model()->options();
  options.num_threads = 1;  // the GUI keeps a core
  std::vector<tracking::StagedTracker> trackers;
  std::vector<QString> names;
  std::string sequence_name;
  std::vector<std::string> categories;
  std::vector<tracking::MaybeBox> truth;
  std::filesystem::path staging;
  if (dataset_mode) {
    options.dataset_dir = request.dataset_dir.toStdString();
    options.results_dir = request.results_dir.toStdString();
    options.dataset.follow_links = request.follow_links;
  } else {
    // A copy of what is loaded (boxes only: the reading and scoring are the
    // job's); staged in a fresh temporary folder that the job removes.
    const ResultsModel* model = inspector_->model();
    for (int i = 0; i < model->size(); ++i) {
      trackers.push_back({model->at(i).name.toStdString(), model->at(i).results});
      names.push_back(model->at(i).name);
    }
    const tracking::SequenceInfo& info = sequence_->sequence()->Info();
    sequence_name = info.name;
    categories = info.categories;
    truth = model->truth();
    QTemporaryDir temp(QDir::temp().filePath("rgbdtrack-benchmark-XXXXXX"));
    if (!temp.isValid()) {
      emit failed(title,
                  tr("Cannot create a temporary folder in %1.").arg(QDir::tempPath()));
      return false;
    }
    temp.setAutoRemove(false);
    staging = temp.path().toStdString();
  }

  auto outcome = std::make_shared<Outcome>();
  JobRunner::Job job = [options,
                        trackers = std::move(trackers),
                        names,
                        sequence_name,
                        categories = std::move(categories),
                        truth = std::move(truth),
                        staging,
                        outcome](const tracking::ProgressCallback& progress) mutable {
    struct Cleanup {
      std::filesystem::path dir;
      ~Cleanup() {
        std::error_code ignored;
        if (!dir.empty()) std::filesystem::remove_all(dir, ignored);
      }
    } cleanup{staging};
    if (!staging.empty()) {
      const tracking::StagedEvaluation staged = tracking::StageSequenceEvaluation(
          staging, sequence_name, categories, truth, trackers);
      options.dataset_dir = staged.dataset_dir;
      options.results_dir = staged.results_dir;
      options.trackers = staged.tracker_names;
      for (std::size_t i = 0; i < names.size(); ++i) {
        outcome->staged.push_back({names[i], staged.tracker_names[i]});
      }
    }
    outcome->report = tracking::EvalJob(options).Run(progress);
  };

  const QString what =
      dataset_mode
          ? tr("dataset %1 with the results in %2")
                .arg(request.dataset_dir, request.results_dir)
          : tr("the %n loaded result(s) on %1", "", static_cast<int>(names.size()))
                .arg(QString::fromStdString(sequence_name));
  QString busy;
  const bool started = jobs_->StartIfIdle(
      tr("benchmark"),
      std::move(job),
      this,
      [this, outcome, report_dir, title](bool ok, bool cancelled, const QString& error) {
        if (!error.isEmpty()) {
          tracking::LogError("benchmark: " + error.toStdString());
          QString text = tr("The benchmark failed: %1").arg(error);
          // ReadDataset's refusal of a sequence linked from outside names
          // the command line's flag; the dialog's box is the GUI's.
          if (error.contains(QLatin1String("--follow-links"))) {
            text +=
                tr("\n\nTo read sequences linked from outside the dataset folder, "
                   "tick “Read sequences linked from outside the dataset” in "
                   "Tracker ▸ Benchmark… and start it again.");
          }
          emit failed(title, text);
          return;
        }
        if (cancelled || !ok || !outcome->report) {
          emit message(tr("Benchmark: cancelled."));
          return;
        }
        // Qt Charts draws the plots with the application's style and fonts,
        // which belong to the GUI thread: one plot a turn of the event loop.
        auto writing = std::make_shared<Writing>();
        writing->report = std::move(*outcome->report);
        writing->staged = std::move(outcome->staged);
        writing->report_dir = report_dir;
        try {
          writing->writer = std::make_unique<HtmlReportWriter>(
              writing->report, std::filesystem::path(report_dir.toStdString()));
        } catch (const std::exception& e) {
          tracking::LogError(std::string("benchmark: ") + e.what());
          emit failed(title, tr("Could not write the report: %1").arg(QString::fromUtf8(e.what())));
          return;
        }
        writing_ = true;
        WriteNextStep(writing);
      },
      &busy);
  if (!started) {
    std::error_code ignored;
    if (!staging.empty()) std::filesystem::remove_all(staging, ignored);
    emit failed(title, busy);
    return false;
  }
  tracking::LogInfo("benchmark: evaluating " + what.toStdString() +
                    "; the report goes to " + report_dir.toStdString());
  emit jobStarted(tr("Benchmarking %1…").arg(what));
  return true;
}

void BenchmarkRunner::WriteNextStep(const std::shared_ptr<Writing>& writing) {
  bool more = false;
  try {
    more = writing->writer->Step();
  } catch (const std::exception& e) {
    writing_ = false;
    tracking::LogError(std::string("benchmark: ") + e.what());
    emit failed(tr("Benchmark"),
                tr("Could not write the report: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  if (more) {
    emit message(tr("Writing the report: step %1 of %2…")
                     .arg(writing->writer->done() + 1)
                     .arg(writing->writer->steps()));
    QTimer::singleShot(0, this, [this, writing] { WriteNextStep(writing); });
    return;
  }
  writing_ = false;
  report_index_ = QDir(writing->report_dir).filePath("index.html");
  QHash<QString, QString> anchors;
  for (const tracking::TrackerEvaluation& t : writing->report.trackers) {
    anchors.insert(QString::fromStdString(t.name), QString::fromStdString(TrackerAnchor(t.name)));
  }
  for (const auto& [name, staged] : writing->staged) {
    anchors.insert(name, QString::fromStdString(TrackerAnchor(staged)));
  }
  inspector_->SetReport(report_index_, anchors);
  tracking::LogInfo("benchmark: wrote the report " + report_index_.toStdString() + " (" +
                    std::to_string(writing->report.trackers.size()) + " trackers, " +
                    std::to_string(writing->report.sequences.size()) + " sequences)");
  emit message(tr("Benchmark report: %1").arg(report_index_));
  emit reportWritten(report_index_);
  OpenUrl(QUrl::fromLocalFile(report_index_));
}

void BenchmarkRunner::ShowDialog() {
  const Request suggested = SuggestedRequest();
  QDialog dialog(window_);
  dialog.setObjectName("benchmarkDialog");
  dialog.setWindowTitle(tr("Benchmark"));
  const auto folder_row = [&dialog](const QString& object_name,
                                    const QString& text,
                                    const QString& placeholder,
                                    const QString& caption) {
    auto* edit = new QLineEdit(text, &dialog);
    edit->setObjectName(object_name);
    edit->setPlaceholderText(placeholder);
    edit->setMinimumWidth(420);
    auto* browse = new QToolButton(&dialog);
    browse->setText(tr("…"));
    QObject::connect(browse, &QToolButton::clicked, &dialog, [&dialog, edit, caption] {
      const QString dir =
          QFileDialog::getExistingDirectory(&dialog, caption, edit->text());
      if (!dir.isEmpty()) edit->setText(dir);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    row->addWidget(browse);
    return std::make_pair(edit, row);
  };
  auto [dataset, dataset_row] =
      folder_row("benchmarkDataset",
                 suggested.dataset_dir,
                 tr("empty: the loaded results on the open sequence"),
                 tr("Dataset folder (DIR/<seq>/ and a manifest)"));
  auto [results, results_row] =
      folder_row("benchmarkResults",
                 suggested.results_dir,
                 tr("RESDIR/<tracker>/<seq>.txt"),
                 tr("Results folder (RESDIR/<tracker>/<seq>.txt)"));
  auto [report, report_row] = folder_row("benchmarkReport",
                                         suggested.report_dir,
                                         QString(),
                                         tr("Write the HTML report into"));
  auto* follow_links =
      new QCheckBox(tr("Read sequences linked from outside the dataset"), &dialog);
  follow_links->setObjectName("benchmarkFollowLinks");
  follow_links->setToolTip(
      tr("A dataset's sequence folders may be symlinks to folders elsewhere (how splits "
         "are assembled). They are refused unless this is ticked, so that a downloaded "
         "dataset cannot make the tool read outside the folder you chose."));
  auto* form = new QFormLayout;
  form->addRow(tr("Dataset"), dataset_row);
  form->addRow(QString(), follow_links);
  form->addRow(tr("Results"), results_row);
  form->addRow(tr("Report folder"), report_row);
  if (!ExecFormDialog(dialog, form,
                      tr("Evaluates as <tt>rgbdtrack eval</tt> does, with the Failures "
                         "dock's threshold, and opens the HTML report. Leave the dataset "
                         "empty to evaluate the results loaded over the open sequence."))) {
    return;
  }
  Start({dataset->text().trimmed(),
         results->text().trimmed(),
         report->text().trimmed(),
         follow_links->isChecked()});
}

}  // namespace rgbd::ui
