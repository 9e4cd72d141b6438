// The URScript subset busboy's emulator runs, parsed: a program is a `def name():` ... `end`
// block of calls, one per line (or a single call on its own, as a secondary one-liner), with
// numbers, lists `[...]`, poses `p[...]`, strings and named arguments `a=1.4`. This is what
// busboy's arm driver sends (urscript/move_script.h) and what small hand-written programs use;
// anything else (expressions, variables, control flow) is refused with the line and the reason,
// as the controller refuses a program it cannot compile.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace busboy {

struct ScriptValue {
  enum class Kind { Number, List, Pose, String };
  Kind kind = Kind::Number;
  double number = 0.0;
  std::vector<double> list;  // List and Pose
  std::string text;          // String
};

struct ScriptArgument {
  std::string name;  // "a" for a=1.4; empty for a positional argument
  ScriptValue value;
};

struct ScriptCall {
  std::string function;
  std::vector<ScriptArgument> arguments;
  int line = 0;  // 1-based, in the program text

  // The positional argument `index` or the named one, whichever is given; null when neither.
  const ScriptValue* argument(std::size_t index, const std::string& name) const;
};

struct ScriptProgram {
  std::string name;  // the def's name; "secondary" for a one-liner
  std::vector<ScriptCall> calls;
};

// A program that does not compile: what() is "line 3: <reason>".
class ScriptError : public std::runtime_error {
 public:
  ScriptError(int line, const std::string& reason)
      : std::runtime_error("line " + std::to_string(line) + ": " + reason), line_(line) {}
  ScriptError(const ScriptError&) = default;
  ScriptError& operator=(const ScriptError&) = default;
  ScriptError(ScriptError&&) = default;
  ScriptError& operator=(ScriptError&&) = default;
  ~ScriptError() override = default;
  int line() const { return line_; }

 private:
  int line_;
};

// Throws ScriptError.
ScriptProgram parseScript(const std::string& text);

}  // namespace busboy
