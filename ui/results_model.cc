#include "ui/results_model.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <exception>
#include <stdexcept>

#include "tracking/io/dataset.h"

namespace rgbd::ui {

ResultsModel::ResultsModel(QObject* parent) : QObject(parent) {}

const std::vector<QColor>& ResultsModel::Palette() {
  // Bright on dark and on colour images, far from the ground truth's green
  // (80, 230, 80) and from each other.
  static const std::vector<QColor> kPalette = {
      QColor(0, 160, 255),    // blue
      QColor(255, 60, 60),    // red
      QColor(255, 150, 0),    // orange
      QColor(200, 110, 255),  // violet
      QColor(0, 230, 230),    // cyan
      QColor(255, 255, 255),  // white
      QColor(255, 120, 190),  // pink
      QColor(160, 120, 70),   // brown
  };
  return kPalette;
}

void ResultsModel::SetSequence(const QString& name, std::vector<tracking::MaybeBox> truth) {
  sequence_name_ = name;
  truth_ = std::move(truth);
  entries_.clear();
  emit changed();
}

void ResultsModel::SetOptions(const tracking::EvaluationOptions& options) {
  if (!options.Check()) throw std::invalid_argument("threshold must be in [0, 1]");
  options_ = options;
  for (LoadedResults& e : entries_) e.analysis = Analyse(e.results, e.name);
  emit changed();
}

tracking::FailureAnalysis ResultsModel::Analyse(
    const std::vector<tracking::TrackResult>& results, const QString& name) const {
  return tracking::AnalyseFailures(results, truth_, options_, name.toStdString());
}

bool ResultsModel::Load(const QString& file, QString* error) {
  std::vector<tracking::TrackResult> results;
  try {
    results = tracking::ReadTrackerResults(file.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  if (results.empty()) {
    if (error) *error = tr("%1: no result lines").arg(file);
    return false;
  }
  Add(TrackerNameFromFile(file, sequence_name_), std::move(results),
      QFileInfo(file).absoluteFilePath());
  return true;
}

int ResultsModel::Add(const QString& name, std::vector<tracking::TrackResult> results,
                      const QString& file) {
  for (int i = 0; i < size(); ++i) {
    LoadedResults& e = entries_[i];
    const bool same = file.isEmpty() ? (e.file.isEmpty() && e.name == name) : e.file == file;
    if (!same) continue;
    e.results = std::move(results);
    e.analysis = Analyse(e.results, e.name);
    emit changed();
    return i;
  }
  LoadedResults entry;
  entry.name = name;
  for (int n = 2; IndexOf(entry.name) >= 0; ++n) entry.name = QString("%1 %2").arg(name).arg(n);
  entry.file = file;
  entry.color = UnusedColor();
  entry.results = std::move(results);
  entry.analysis = Analyse(entry.results, entry.name);
  entries_.push_back(std::move(entry));
  emit changed();
  return size() - 1;
}

void ResultsModel::Remove(int index) {
  if (index < 0 || index >= size()) return;
  entries_.erase(entries_.begin() + index);
  emit changed();
}

void ResultsModel::Clear() {
  if (entries_.empty()) return;
  entries_.clear();
  emit changed();
}

void ResultsModel::SetVisible(int index, bool visible) {
  if (index < 0 || index >= size() || entries_[index].visible == visible) return;
  entries_[index].visible = visible;
  emit changed();
}

int ResultsModel::IndexOf(const QString& name) const {
  for (int i = 0; i < size(); ++i) {
    if (entries_[i].name == name) return i;
  }
  return -1;
}

QStringList ResultsModel::names() const {
  QStringList list;
  for (const LoadedResults& e : entries_) list << e.name;
  return list;
}

QColor ResultsModel::UnusedColor() const {
  const std::vector<QColor>& palette = Palette();
  for (const QColor& c : palette) {
    const bool used = std::any_of(entries_.begin(), entries_.end(),
                                  [&c](const LoadedResults& e) { return e.color == c; });
    if (!used) return c;
  }
  return palette[entries_.size() % palette.size()];
}

QString ResultsModel::TrackerNameFromFile(const QString& file, const QString& sequence) {
  const QFileInfo info(file);
  const QString base = info.completeBaseName();
  if (!sequence.isEmpty()) {
    if (base == sequence) {
      const QString folder = info.absoluteDir().dirName();
      if (!folder.isEmpty()) return folder;
    }
    const QString suffix = "_" + sequence;
    if (base.endsWith(suffix) && base.size() > suffix.size()) {
      return base.left(base.size() - suffix.size());
    }
  }
  return base;
}

}  // namespace rgbd::ui
