// The tools' command lines, read by CLI11 and worded by the project. A tool binds each option to
// the field it sets and the reader of its value (cli/value_readers.h), then parses once. CLI11
// splits the line into options, values and stray arguments; this class turns whatever is wrong
// into the project's messages, in one place, so every tool words the same problem the same way:
//   unknown argument '--fast' (see --help)
//   --scenes needs a value (see --help)
//   --scenes: expected a whole number of at least 1, got '0'
//   --seed: given more than once ('1', then '2')
//   --paper: takes no value, got 'yes'
// Parsing prints nothing and never exits, so that it can be tested. The bound targets must outlive
// parse().
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/value_readers.h"

namespace busboy::cli {

class CommandLine {
 public:
  // -h and --help set `help_asked`, --version `version_asked`. Asking for either wins over any
  // problem on the line: someone who cannot get a command right should still get the help.
  CommandLine(bool& help_asked, bool& version_asked);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;
  CommandLine(CommandLine&&) = delete;
  CommandLine& operator=(CommandLine&&) = delete;

  // A flag, given at most once: `target` becomes `when_given`.
  void flag(const std::string& name, bool& target, bool when_given = true);

  // An option with one value, given at most once; `read` is a cli::Reader (or any callable taking
  // the text and returning a Reading) whose value is assigned to `target`. An option that is
  // absent leaves its target's default.
  template <typename Target, typename Read>
  void option(const std::string& name, Target& target, Read read) {
    addValue(name, Repeats::Refused, [&target, read = std::move(read)](const std::string& text) {
      auto reading = read(text);
      if (reading.value) target = std::move(*reading.value);
      return reading.problem;
    });
  }
  // An option whose value is any text, such as a file name.
  void option(const std::string& name, std::optional<std::string>& target) {
    option(name, target, anyText());
  }

  // An option that may be given again: each value is appended to `target`.
  void repeatable(const std::string& name, std::vector<std::string>& target);

  // The tool's one positional argument; `name` is for CLI11 only, a tool words "is required"
  // itself.
  void positional(const std::string& name, std::string& target);

  // Reads `args` (the arguments after the program's name) into the bound targets. Returns the
  // message for the first problem, or "" when the line is valid or asks for help. Problems are
  // looked for in this order: arguments that are no option of the tool (they may shift the
  // meaning of the rest), a missing value, then each option in the order given.
  std::string parse(const std::vector<std::string>& args);

  // Whether `name` was on the line; for rules between options, after parse().
  bool given(const std::string& name) const;

 private:
  enum class Repeats { Refused, Allowed };
  using Store = std::function<std::string(const std::string& text)>;  // "" or what is wrong

  void addValue(const std::string& name, Repeats repeats, Store store);

  struct Parser;  // CLI11's state, kept out of this header so that only command_line.cpp compiles
                  // CLI11
  std::unique_ptr<Parser> parser_;
  bool& help_asked_;
  bool& version_asked_;
};

// The message for something a tool needs and did not get: "--out is required (see --help)".
std::string required(const std::string& what);

}  // namespace busboy::cli
