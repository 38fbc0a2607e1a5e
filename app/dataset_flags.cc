// The command-line flags shared by the commands that read a dataset.

#include <string>

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace rgbd::app {

CLI::Option* AddFollowLinksFlag(CLI::App* sub, bool* follow_links, const char* with) {
  return sub->add_flag(
      "--follow-links",
      *follow_links,
      std::string(with) + (*with == '\0' ? "Read" : "read") +
          " sequence folders that are symlinks to folders outside the dataset "
          "folder (how splits are assembled from links); by default such a dataset is "
          "refused, so that a downloaded dataset cannot make the tool read elsewhere. "
          "Files inside each sequence stay confined to its own folder either way");
}

}  // namespace rgbd::app
