// Command-line options of busboy-ursim, parsed without side effects so they can be tested.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "emulator/ursim.h"

namespace busboy {

struct UrsimCommandLine {
  UrsimOptions emulator;
  std::optional<std::string> ports_file;  // the bound ports as JSON, for scripts and tests
  std::optional<std::string> cell_file;   // --cell: the arm is the file's robot.arm
  std::optional<double> duration_s;       // stop after this long (wall s); default: until a signal
  bool help = false;
  bool version = false;  // --version
};

struct UrsimParse {
  UrsimCommandLine options;
  std::string error;
};

UrsimParse parseUrsimOptions(const std::vector<std::string>& args);
std::string ursimHelpText();

}  // namespace busboy
