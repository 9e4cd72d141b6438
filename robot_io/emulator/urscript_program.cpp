#include "emulator/urscript_program.h"

#include <cctype>
#include <charconv>
#include <sstream>

namespace busboy {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool isName(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Reads one call's arguments from `text` at `pos`, after its '('.
class ArgumentReader {
 public:
  ArgumentReader(const std::string& text, std::size_t pos, int line)
      : text_(text), pos_(pos), line_(line) {}

  std::vector<ScriptArgument> read() {
    std::vector<ScriptArgument> out;
    skipSpace();
    if (peek() == ')') return finish(out);
    for (;;) {
      ScriptArgument a;
      const std::size_t save = pos_;
      std::string word = readWord();
      skipSpace();
      if (!word.empty() && peek() == '=') {
        ++pos_;
        a.name = word;
      } else {
        pos_ = save;
      }
      a.value = readValue();
      out.push_back(std::move(a));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ')') return finish(out);
      fail("expected ',' or ')' at column " + std::to_string(pos_ + 1));
    }
  }

 private:
  std::vector<ScriptArgument> finish(std::vector<ScriptArgument>& out) {
    ++pos_;
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected text after the call: '" + text_.substr(pos_) + "'");
    return std::move(out);
  }
  [[noreturn]] void fail(const std::string& why) const { throw ScriptError(line_, why); }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  std::string readWord() {
    skipSpace();
    const std::size_t b = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      ++pos_;
    return text_.substr(b, pos_ - b);
  }
  double readNumber() {
    skipSpace();
    const char* b = text_.data() + pos_;
    const char* e = text_.data() + text_.size();
    if (*b == '+') ++b;
    double v = 0.0;
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr == b) {
      fail("expected a number at column " + std::to_string(pos_ + 1) + " ('" +
           text_.substr(pos_, 12) + "')");
    }
    pos_ = static_cast<std::size_t>(r.ptr - text_.data());
    return v;
  }
  std::vector<double> readList() {
    ++pos_;  // '['
    std::vector<double> out;
    skipSpace();
    if (peek() == ']') {
      ++pos_;
      return out;
    }
    for (;;) {
      out.push_back(readNumber());
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        return out;
      }
      fail("expected ',' or ']' in a list at column " + std::to_string(pos_ + 1));
    }
  }
  ScriptValue readValue() {
    skipSpace();
    ScriptValue v;
    if (peek() == '[') {
      v.kind = ScriptValue::Kind::List;
      v.list = readList();
    } else if (peek() == 'p' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '[') {
      ++pos_;
      v.kind = ScriptValue::Kind::Pose;
      v.list = readList();
      if (v.list.size() != 6)
        fail("a pose has 6 numbers, this one " + std::to_string(v.list.size()));
    } else if (peek() == '"') {
      const std::size_t end = text_.find('"', pos_ + 1);
      if (end == std::string::npos) fail("a string is not closed");
      v.kind = ScriptValue::Kind::String;
      v.text = text_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end + 1;
    } else {
      v.number = readNumber();
    }
    return v;
  }

  const std::string& text_;
  std::size_t pos_;
  int line_;
};

ScriptCall parseCall(const std::string& statement, int line) {
  const std::size_t open = statement.find('(');
  if (open == std::string::npos || statement.back() != ')') {
    throw ScriptError(
        line, "'" + statement + "' is not a call this controller runs (only calls, one per line)");
  }
  ScriptCall call;
  call.function = trim(statement.substr(0, open));
  call.line = line;
  if (!isName(call.function))
    throw ScriptError(line, "'" + call.function + "' is not a function name");
  call.arguments = ArgumentReader(statement, open + 1, line).read();
  return call;
}

}  // namespace

const ScriptValue* ScriptCall::argument(std::size_t index, const std::string& name) const {
  for (const ScriptArgument& a : arguments)
    if (a.name == name) return &a.value;
  if (index < arguments.size() && arguments[index].name.empty()) return &arguments[index].value;
  return nullptr;
}

ScriptProgram parseScript(const std::string& text) {
  std::istringstream in(text);
  std::string raw;
  ScriptProgram program;
  int line = 0;
  bool in_def = false, ended = false;
  while (std::getline(in, raw)) {
    ++line;
    std::string s = trim(raw);
    if (const std::size_t hash = s.find('#'); hash != std::string::npos)
      s = trim(s.substr(0, hash));
    if (s.empty()) continue;
    if (ended) throw ScriptError(line, "text after the program's end: '" + s + "'");
    if (!in_def && program.calls.empty() && s.rfind("def ", 0) == 0) {
      const std::string head = trim(s.substr(4));
      const std::size_t paren = head.find("():");
      if (paren == std::string::npos || paren + 3 != head.size() ||
          !isName(head.substr(0, paren))) {
        throw ScriptError(line, "expected 'def <name>():', got '" + s + "'");
      }
      program.name = head.substr(0, paren);
      in_def = true;
      continue;
    }
    if (s == "end") {
      if (!in_def) throw ScriptError(line, "'end' without a 'def'");
      in_def = false;
      ended = true;
      continue;
    }
    if (s.rfind("def ", 0) == 0) throw ScriptError(line, "a def inside a program is not supported");
    program.calls.push_back(parseCall(s, line));
    if (!in_def && program.name.empty()) {
      program.name = "secondary";
      ended = true;  // a one-liner is one call
    }
  }
  if (in_def) throw ScriptError(line, "the program '" + program.name + "' has no 'end'");
  if (program.name.empty()) throw ScriptError(line, "the program is empty");
  return program;
}

}  // namespace busboy
