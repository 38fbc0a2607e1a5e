#pragma once

// Shared by the fuzz targets of tests/fuzz (see README.md there). Each target
// writes the fuzzer's bytes as the files of a sequence (or annotation, or
// report) in a private temporary folder and calls the project's own reader on
// it, exactly as `rgbdtrack` does. The contract under test: a reader either
// returns or throws tracking::DataError; anything else (another exception, a
// crash, a sanitizer report, a hang, memory over the fuzzer's limit) is a bug.

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tracking/core/data_error.h"

namespace rgbd::fuzz {

// The separator between the parts of one input (a line of its own), so that
// one input can hold several files: "frames.json \n--8<--\n init.txt".
inline constexpr std::string_view kPartSeparator = "\n--8<--\n";

// The first `count` parts of the input; missing parts are absent (not empty).
std::vector<std::string> SplitParts(const uint8_t* data, std::size_t size, std::size_t count);

// A fresh, empty folder for this input (the same path each time, emptied),
// inside a private temporary folder of this process that is removed at exit.
std::filesystem::path FreshFolder(const std::string& name);

// Writes a small valid colour image (8-bit, 3 channels) and depth image
// (16-bit) to these paths, so that a reader gets past "image not found" and
// the header checks to the text the fuzzer writes.
void WriteTinyImages(const std::filesystem::path& color, const std::filesystem::path& depth);

// Writes `contents` to `file`.
void WriteFile(const std::filesystem::path& file, const std::string& contents);

// Aborts when the message is empty or longer than a few lines' worth (the
// readers quote excerpts, never whole inputs).
void CheckMessage(const tracking::DataError& error);

// Whether RGBD_FUZZ_VERBOSE is set: the replayer then prints each refusal.
bool Verbose();

// Runs `read`; a DataError is the expected refusal of bad input and is
// swallowed (its message is checked to name something). Every other
// exception escapes, and libFuzzer reports it as a crash.
template <typename Read>
void Expect(Read&& read) {
  try {
    read();
  } catch (const tracking::DataError& error) {
    CheckMessage(error);
    if (Verbose()) std::fprintf(stderr, "refused: %s\n", error.what());
  }
}

}  // namespace rgbd::fuzz
