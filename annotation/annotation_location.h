#pragma once

#include <filesystem>
#include <string>

namespace rgbd::annotation {

// Where a sequence's annotation file lives. Beside the sequence,
// <dir>/<name>.rgbdann, when the folder can be written; else (a dataset on a
// read-only mount, an unpacked archive of someone else's) in the user's data
// folder, <data_home>/rgbdtrack/annotations/<name>-<16 hex digits of the
// folder's absolute path>/<name>.rgbdann, so that every read-only sequence
// can still be annotated, each in a folder of its own.
std::filesystem::path AnnotationFileFor(const std::filesystem::path& dir,
                                        const std::string& name,
                                        bool dir_writable,
                                        const std::filesystem::path& data_home);

// $XDG_DATA_HOME, else $HOME/.local/share, else the system's temporary folder.
std::filesystem::path UserDataHome();

// Whether this process may create files in `dir` (access(2), W_OK | X_OK).
bool IsWritableFolder(const std::filesystem::path& dir);

}  // namespace rgbd::annotation
