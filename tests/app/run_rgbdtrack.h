#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/test_support.h"

namespace rgbd::test {

// What a run of the real rgbdtrack binary printed.
struct CommandRun {
  int status = -1;     // exit code; -1 when it did not exit normally
  std::string out;     // stdout
  std::string err;     // stderr
  std::string output;  // stdout then stderr, for messages that may be on either
};

// Runs `rgbdtrack ARGS` (RGBDTRACK_BINARY, set by CMake) through the shell,
// with `env` (e.g. "env -u DISPLAY") in front.
inline CommandRun RunRgbdtrack(const std::string& args, const std::string& env = "") {
  char err_name[] = "/tmp/rgbdtrack_stderr_XXXXXX";
  const int fd = mkstemp(err_name);
  CommandRun run;
  if (fd < 0) return run;
  close(fd);
  const std::string command =
      env + " " + RGBDTRACK_BINARY + " " + args + " 2>" + err_name + " </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe) {
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  run.err = ReadFile(err_name);
  std::remove(err_name);
  run.output = run.out + run.err;
  return run;
}

}  // namespace rgbd::test
