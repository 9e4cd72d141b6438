// Shared by the option parsers' tests: a command line that must be refused, and the exact
// message it must be refused with.
#pragma once

#include <string>
#include <vector>

namespace busboy::test {

struct BadLine {
  std::vector<std::string> args;
  std::string message;
};

}  // namespace busboy::test
