// rgbdtrack convert: ground truth from one benchmark format to another
// (DESIGN.md sections 3 and 8), for one sequence, a .rgbdann or a whole
// dataset. The formats are read and written by the GUI's own import and
// export code (annotation/export.h); this file only chooses what to read,
// where to write, and refuses to overwrite.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "annotation/annotation_io.h"
#include "annotation/export.h"
#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/data_error.h"
#include "tracking/core/parallel_for.h"
#include "tracking/core/text_io.h"
#include "tracking/io/dataset.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::app {
namespace {

namespace fs = std::filesystem;
using annotation::GroundTruthFormat;
using tracking::DataError;

struct ConvertOptions {
  std::string sequence;    // a sequence folder (its own ground truth)
  std::string dataset;     // a dataset folder
  std::string annotation;  // a .rgbdann file
  std::string input;       // a ground-truth file in the format --from names
  std::string from = "auto";
  std::string to;
  std::string out;
  std::string name;  // the sequence name written (PTB's <name>.txt, CSV's <name>.csv)
  int length = -1;   // frames of the sequence; -1: the ground truth's own
  int mot_id = -1;   // MOT: the object read and the id written; -1: the only one, 1
  int threads = 1;
  bool force = false;
  bool confirmed_only = false;
  bool follow_links = false;  // --dataset
};

// One sequence's conversion, planned (and checked) before anything is written.
struct Conversion {
  std::string name;  // of the input, for PTB's and CSV's file names
  fs::path in_dir;
  fs::path annotation_file;  // a .rgbdann to read instead of ground truth
  std::optional<GroundTruthFormat> from;
  int length = -1;
  fs::path out_dir;
  std::string out_name;
  std::vector<fs::path> outputs;  // the files the export will write
  std::vector<fs::path> inputs;   // the files read: never written
  std::vector<std::string> categories;
  std::string error;  // a dataset sequence that cannot be converted
};

struct Outcome {
  bool ok = false;
  int frames = 0;
  int boxes = 0;
  std::vector<fs::path> files;
  std::string error;
};

std::string FormatNames() {
  std::string names;
  for (GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
    names += names.empty() ? "" : ", ";
    names += annotation::ToString(format);
  }
  return names;
}

std::optional<GroundTruthFormat> ParseFrom(const std::string& from) {
  if (tracking::ToLower(tracking::Trim(from)) == "auto") return std::nullopt;
  return annotation::ParseGroundTruthFormat(from);
}

// Checked while parsing, so that a bad combination is one usage message.
void Validate(const ConvertOptions& options) {
  const int sources = !options.sequence.empty() + !options.dataset.empty() +
                      !options.annotation.empty() + !options.input.empty();
  if (sources != 1) {
    throw CLI::ValidationError("--sequence/--dataset/--annotation/--input",
                               "give exactly one of them");
  }
  if (!annotation::ParseGroundTruthFormat(options.to)) {
    throw CLI::ValidationError("--to",
                               "\"" + options.to + "\" is none of " + FormatNames());
  }
  const std::optional<GroundTruthFormat> from = ParseFrom(options.from);
  if (!from && tracking::ToLower(tracking::Trim(options.from)) != "auto") {
    throw CLI::ValidationError(
        "--from", "\"" + options.from + "\" is none of auto, " + FormatNames());
  }
  if (!options.input.empty() && !from) {
    throw CLI::ValidationError("--input", "name the file's format with --from");
  }
  if (!options.annotation.empty() && from) {
    throw CLI::ValidationError("--from",
                               "an --annotation file is a .rgbdann; drop --from");
  }
  if (!options.annotation.empty() && options.length >= 0) {
    throw CLI::ValidationError(
        "--length", "a .rgbdann has its own length; --length is for ground truth");
  }
  if (!options.dataset.empty() && !options.name.empty()) {
    throw CLI::ValidationError("--name", "a dataset's sequences keep their own names");
  }
  if (!options.name.empty() && !tracking::IsPlainName(options.name)) {
    throw CLI::ValidationError("--name",
                               "\"" + options.name + "\" is not a plain file name");
  }
}

bool Exists(const fs::path& file) {
  std::error_code ec;
  return fs::symlink_status(file, ec).type() != fs::file_type::not_found && !ec;
}

bool SameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return Exists(a) && Exists(b) && fs::equivalent(a, b, ec) && !ec;
}

// The files of `format` in `dir` that are there: what the import reads.
std::vector<fs::path> PresentFiles(GroundTruthFormat format,
                                   const fs::path& dir,
                                   const std::string& name) {
  std::vector<fs::path> files;
  for (const fs::path& file : annotation::GroundTruthFiles(format, dir, name)) {
    if (Exists(file)) files.push_back(file);
  }
  return files;
}

// MOT has no row for the frames without a box, so its trailing absent frames
// are only known from the sequence's length: the folder's frames when it is
// a readable sequence.
int DefaultLength(const Conversion& c, int length) {
  if (length >= 0 || c.from != GroundTruthFormat::kMot) return length;
  try {
    return tracking::ReadSequenceInfo(c.in_dir).Length();
  } catch (const std::exception&) {
    return -1;  // a folder of ground truth alone (not a sequence the readers know)
  }
}

// The input side of a sequence folder: its ground truth, in `from` or the
// format found there. Sets c.error when there is none.
void PlanSequenceInput(Conversion& c, std::optional<GroundTruthFormat> from, int length) {
  c.from = from ? from : annotation::DetectGroundTruthFormat(c.in_dir, c.name);
  if (!c.from) {
    c.error = DataError(c.in_dir.string(),
                        "no ground truth: expected " + c.name +
                            ".txt (PTB), groundtruth.txt (VOT, LaSOT, GOT-10k), " +
                            c.name + ".csv or gt/gt.txt (MOT)")
                  .what();
    return;
  }
  c.inputs = PresentFiles(*c.from, c.in_dir, c.name);
  c.length = DefaultLength(c, length);
}

void PlanOutput(Conversion& c,
                GroundTruthFormat to,
                const fs::path& out_dir,
                const std::string& out_name) {
  c.out_dir = out_dir;
  c.out_name = out_name;
  c.outputs = annotation::GroundTruthFiles(to, out_dir, out_name);
}

// --input FILE: the folder and the name it stands for, checked to be the file
// that the format reads (the tag and label files are found beside it).
Conversion PlanInputFile(const ConvertOptions& options) {
  const GroundTruthFormat from = *ParseFrom(options.from);
  const fs::path file = options.input;
  if (!tracking::IsFile(file)) throw DataError(file.string(), "no such file");
  Conversion c;
  c.from = from;
  c.in_dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (from == GroundTruthFormat::kPtb || from == GroundTruthFormat::kCsv) {
    c.name = file.stem().string();
  } else {
    if (from == GroundTruthFormat::kMot) c.in_dir = c.in_dir.parent_path();
    if (c.in_dir.empty()) c.in_dir = ".";
    c.name = tracking::SequenceNameOf(c.in_dir);
  }
  const fs::path expected = annotation::GroundTruthFiles(from, c.in_dir, c.name).front();
  if (expected.lexically_normal() != file.lexically_normal()) {
    throw DataError(file.string(),
                    std::string("is not named as ") + annotation::ToString(from) +
                        " names its ground truth (" + expected.filename().string() +
                        (from == GroundTruthFormat::kMot ? " in a gt/ folder" : "") +
                        ")");
  }
  c.inputs = PresentFiles(from, c.in_dir, c.name);
  c.inputs.push_back(file);
  c.length = DefaultLength(c, options.length);
  return c;
}

// Refuses, before anything is written, to write outside `out_root`, over an
// input file (ever), or over an existing file (without --force). Throws
// DataError naming the file.
void CheckOutputs(const std::vector<Conversion>& conversions,
                  const std::vector<fs::path>& extra_outputs,
                  const fs::path& out_root,
                  bool force) {
  std::vector<fs::path> existing;
  const auto check = [&](const fs::path& file, const std::vector<fs::path>& inputs) {
    if (!tracking::IsInsideFolder(file, out_root)) {
      throw DataError(file.string(),
                      "lies outside the output folder " + out_root.string() +
                          " once symlinks are resolved; refused");
    }
    for (const fs::path& input : inputs) {
      if (SameFile(file, input)) {
        throw DataError(file.string(),
                        "is the input ground truth; refusing to overwrite it (even with "
                        "--force): choose another --out");
      }
    }
    if (Exists(file)) existing.push_back(file);
  };
  for (const Conversion& c : conversions) {
    if (!c.error.empty()) continue;
    for (const fs::path& file : c.outputs) check(file, c.inputs);
  }
  std::vector<fs::path> inputs;
  for (const Conversion& c : conversions) {
    inputs.insert(inputs.end(), c.inputs.begin(), c.inputs.end());
  }
  for (const fs::path& file : extra_outputs) check(file, inputs);
  if (!existing.empty() && !force) {
    const std::string more =
        existing.size() > 1 ? " (and " + std::to_string(existing.size() - 1) + " more)"
                            : "";
    throw DataError(existing.front().string(),
                    "exists" + more + "; nothing was written (--force overwrites)");
  }
}

Outcome Convert(const Conversion& c,
                GroundTruthFormat to,
                const ConvertOptions& options) {
  Outcome outcome;
  const annotation::AnnotationTrack track = [&] {
    if (!c.annotation_file.empty()) return annotation::ReadAnnotation(c.annotation_file);
    annotation::ImportOptions import;
    import.length = c.length;
    import.sequence_name = c.name;
    import.mot_id = options.mot_id;
    return annotation::ImportGroundTruth(*c.from, c.in_dir, import);
  }();
  annotation::ExportOptions exported;
  exported.confirmed_only = options.confirmed_only;
  exported.sequence_name = c.out_name;
  if (options.mot_id >= 0) exported.mot_id = options.mot_id;
  outcome.files = annotation::ExportGroundTruth(track, to, c.out_dir, exported);
  outcome.frames = track.Length();
  for (const annotation::FrameAnnotation& frame : track.Frames()) {
    const bool kept =
        frame.IsAnnotated() && (!options.confirmed_only || frame.IsConfirmed());
    outcome.boxes += kept && frame.box.has_value();
  }
  outcome.ok = true;
  return outcome;
}

std::string FileNames(const std::vector<fs::path>& files, const fs::path& dir) {
  std::string text;
  for (const fs::path& file : files) {
    text += text.empty() ? "" : ", ";
    text += file.lexically_relative(dir).string();
  }
  return text;
}

int RunOne(const ConvertOptions& options) {
  const GroundTruthFormat to = *annotation::ParseGroundTruthFormat(options.to);
  Conversion c;
  if (!options.annotation.empty()) {
    c.annotation_file = options.annotation;
    c.name = c.annotation_file.stem().string();
    c.inputs = {c.annotation_file};
  } else if (!options.input.empty()) {
    c = PlanInputFile(options);
  } else {
    c.in_dir = options.sequence;
    if (!tracking::IsFolder(c.in_dir))
      throw DataError(c.in_dir.string(), "no such sequence folder");
    c.name = tracking::SequenceNameOf(c.in_dir);
    PlanSequenceInput(c, ParseFrom(options.from), options.length);
    if (!c.error.empty()) throw std::runtime_error(c.error);
  }
  const std::string out_name = options.name.empty() ? c.name : options.name;
  if (!tracking::IsPlainName(out_name)) {
    throw DataError(
        c.in_dir.string(),
        "the sequence name \"" + out_name + "\" is not a plain file name; give --name");
  }
  PlanOutput(c, to, options.out, out_name);
  CheckOutputs({c}, {}, options.out, options.force);
  const Outcome outcome = Convert(c, to, options);
  std::cout << "wrote " << FileNames(outcome.files, options.out) << " in " << options.out
            << " (" << annotation::ToString(to) << ", from "
            << (c.from ? annotation::ToString(*c.from) : "rgbdann") << "; "
            << outcome.frames << " frames, " << outcome.boxes << " with a box)\n";
  return 0;
}

int RunDataset(const ConvertOptions& options) {
  const GroundTruthFormat to = *annotation::ParseGroundTruthFormat(options.to);
  const std::optional<GroundTruthFormat> from = ParseFrom(options.from);
  tracking::DatasetOptions dataset_options;
  dataset_options.follow_links = options.follow_links;
  const tracking::Dataset dataset =
      tracking::ReadDataset(options.dataset, dataset_options);
  const fs::path out = options.out;
  std::vector<Conversion> conversions;
  for (const tracking::DatasetSequence& sequence : dataset.sequences) {
    Conversion c;
    c.name = sequence.name;
    c.in_dir = sequence.dir;
    c.categories = sequence.categories;
    PlanSequenceInput(c, from, options.length);
    PlanOutput(c, to, out / sequence.name, sequence.name);
    conversions.push_back(std::move(c));
  }
  // The converted sequences' manifest, so that the output is a dataset
  // itself, whatever the format (MOT's and CSV's files are found by no
  // listing); not when the output is the dataset folder, whose list it is.
  const bool in_place = SameFile(out, dataset.dir);
  const fs::path manifest = out / "manifest.json";
  CheckOutputs(conversions,
               in_place ? std::vector<fs::path>{} : std::vector<fs::path>{manifest},
               out,
               options.force);

  const int n = static_cast<int>(conversions.size());
  std::vector<Outcome> outcomes(conversions.size());
  ProgressBar bar(std::string("convert to ") + annotation::ToString(to));
  tracking::ParallelFor(
      n,
      options.threads,
      [&](int i, const tracking::ItemProgress&) {
        const Conversion& c = conversions[static_cast<std::size_t>(i)];
        Outcome& outcome = outcomes[static_cast<std::size_t>(i)];
        if (!c.error.empty()) {
          outcome.error = c.error;
          return true;
        }
        try {
          outcome = Convert(c, to, options);
        } catch (const std::exception& e) {
          // One bad sequence is reported; the others are still converted.
          outcome.error = e.what();
        }
        return true;
      },
      [&bar](double fraction) {
        bar.Update(fraction);
        return true;
      });
  bar.Finish();

  std::vector<tracking::ManifestEntry> converted;
  std::map<std::string, int> formats_read;
  int failed = 0;
  long frames = 0;
  long boxes = 0;
  for (std::size_t i = 0; i < conversions.size(); ++i) {
    const Outcome& outcome = outcomes[i];
    if (!outcome.ok) {
      ++failed;
      std::cerr << "rgbdtrack: error: " << conversions[i].name << ": " << outcome.error
                << "\n";
      continue;
    }
    converted.push_back({conversions[i].name, conversions[i].categories});
    ++formats_read[annotation::ToString(*conversions[i].from)];
    frames += outcome.frames;
    boxes += outcome.boxes;
  }
  if (!converted.empty() && !in_place) tracking::WriteManifest(manifest, converted);
  std::string read;
  for (const auto& [format, count] : formats_read) {
    read += (read.empty() ? "" : ", ") + format + " " + std::to_string(count);
  }
  std::cout << "converted " << converted.size() << " of " << n << " sequences to "
            << annotation::ToString(to) << " in " << out.string() << " (from "
            << (read.empty() ? "none" : read) << "; " << frames << " frames, " << boxes
            << " with a box)";
  if (failed > 0) std::cout << "; " << failed << " failed";
  std::cout << "\n";
  return failed > 0 ? 1 : 0;
}

}  // namespace

void RegisterConvertCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<ConvertOptions>();
  const std::string names = FormatNames();
  CLI::App* sub =
      app.add_subcommand("convert",
                         "Convert ground truth between benchmark formats (" + names +
                             "), for a sequence, a .rgbdann or a whole dataset");
  sub->add_option("--sequence,sequence",
                  options->sequence,
                  "A sequence folder: its own ground truth is read");
  sub->add_option(
      "--dataset",
      options->dataset,
      "A dataset folder (DIR/<seq>/, manifest.json, manifest.csv or list.txt): "
      "every sequence, written as OUT/<seq>/ with OUT/manifest.json");
  sub->add_option("--annotation", options->annotation, "A .rgbdann annotation file");
  sub->add_option("--input",
                  options->input,
                  "A ground-truth file in the format --from names (PTB's <seq>.txt, "
                  "groundtruth.txt with its tag or label files beside it, <seq>.csv, "
                  "gt/gt.txt)");
  sub->add_option("--from",
                  options->from,
                  "The input's format: auto (found from the files) or one of " + names)
      ->capture_default_str();
  sub->add_option("--to", options->to, "The format to write: " + names)->required();
  sub->add_option("--out",
                  options->out,
                  "The output folder (with --dataset, one folder per sequence in it)")
      ->required();
  sub->add_option("--name",
                  options->name,
                  "The sequence name of PTB's <name>.txt and CSV's <name>.csv (default: "
                  "the input's)");
  sub->add_option("--length",
                  options->length,
                  "The sequence's number of frames: shorter ground truth is padded with "
                  "frames without annotation, longer is cut (default: the ground truth's "
                  "own; MOT: the sequence folder's frames, else its last row)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--mot-id",
                  options->mot_id,
                  "MOT: the object to read (default: the only one) and the id to write "
                  "(default 1)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--confirmed-only",
                options->confirmed_only,
                "Write only the frames a person confirmed (from a .rgbdann: not the "
                "unreviewed proposals or interpolated frames)");
  sub->add_flag("--force", options->force, "Overwrite existing output files");
  sub->add_option("--threads",
                  options->threads,
                  "With --dataset: sequences converted in parallel (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  AddFollowLinksFlag(sub, &options->follow_links, "With --dataset: ");
  sub->callback([&action, options] {
    Validate(*options);
    action = [options] {
      return options->dataset.empty() ? RunOne(*options) : RunDataset(*options);
    };
  });
}

}  // namespace rgbd::app
