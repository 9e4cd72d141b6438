#include "cli/command_line.h"

#include <map>

#include <CLI/CLI.hpp>

namespace busboy::cli {

// Named, not anonymous: CommandLine::Parser, which has external linkage, holds these.
namespace command_line_detail {

enum class Kind { Flag, Value, RepeatableValue };

// What the tool bound to one of CLI11's options.
struct Binding {
  std::string name;  // as the messages name it
  Kind kind = Kind::Value;
  std::function<std::string(const std::string& text)> store;  // "" or what is wrong with the text
};

}  // namespace command_line_detail

using command_line_detail::Binding;
using command_line_detail::Kind;

namespace {

// "--scenes=" names the option "--scenes".
std::string optionName(const std::string& arg) { return arg.substr(0, arg.find('=')); }

}  // namespace

struct CommandLine::Parser {
  CLI::App app;
  CLI::Option* help = nullptr;
  CLI::Option* version = nullptr;
  std::map<const CLI::Option*, Binding> bindings;
};

CommandLine::CommandLine(bool& help_asked, bool& version_asked)
    : parser_(std::make_unique<Parser>()), help_asked_(help_asked), version_asked_(version_asked) {
  CLI::App& app = parser_->app;
  // The tools print their own, hand-written help, so CLI11's generated one is switched off.
  app.set_help_flag();
  // CLI11 would refuse unknown arguments in its own words; keeping them lets parse() word them.
  app.allow_extras();
  parser_->help = app.add_flag("-h,--help");
  parser_->version = app.add_flag("--version");
}

CommandLine::~CommandLine() = default;

void CommandLine::flag(const std::string& name, bool& target, bool when_given) {
  CLI::Option* option = parser_->app.add_flag(name);
  parser_->bindings[option] =
      Binding{name, Kind::Flag, [&target, when_given](const std::string& text) -> std::string {
                // CLI11 records a bare flag as "true" and "--flag=x" as "x".
                if (text != "true") return "takes no value, got '" + text + "'";
                target = when_given;
                return {};
              }};
}

void CommandLine::repeatable(const std::string& name, std::vector<std::string>& target) {
  addValue(name, Repeats::Allowed, [&target](const std::string& text) {
    target.push_back(text);
    return std::string();
  });
}

void CommandLine::positional(const std::string& name, std::string& target) {
  // A name without dashes makes a positional argument; once it has its value, CLI11 keeps any
  // further one among the extras, which parse() reports.
  CLI::Option* option =
      parser_->app.add_option(name)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  parser_->bindings[option] = Binding{name, Kind::Value, [&target](const std::string& text) {
                                        target = text;
                                        return std::string();
                                      }};
}

void CommandLine::addValue(const std::string& name, Repeats repeats, Store store) {
  // TakeAll keeps every value given, so that parse() can word a repeat instead of CLI11.
  CLI::Option* option =
      parser_->app.add_option(name)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  parser_->bindings[option] = Binding{
      name, repeats == Repeats::Allowed ? Kind::RepeatableValue : Kind::Value, std::move(store)};
}

std::string CommandLine::parse(const std::vector<std::string>& args) {
  CLI::App& app = parser_->app;
  std::string missing_value;
  try {
    std::vector<std::string> last_first(args.rbegin(),
                                        args.rend());  // the order CLI11 takes them in
    app.parse(last_first);
  } catch (const CLI::ArgumentMismatch&) {
    // CLI11 takes the argument after an option as its value whatever it looks like, so a value
    // can only be missing when the option is the last argument.
    missing_value = optionName(args.back()) + " needs a value (see --help)";
  } catch (const CLI::ParseError& e) {
    return e
        .what();  // none is expected with extras allowed; say what CLI11 says rather than hide it
  }
  if (parser_->help->count() > 0) {
    help_asked_ = true;
    return {};
  }
  if (parser_->version->count() > 0) {
    version_asked_ = true;
    return {};
  }
  for (const std::string& extra : app.remaining()) {
    // "--" only ends the options (so that a folder may start with a dash); CLI11 keeps it too.
    if (extra != "--") return "unknown argument '" + extra + "' (see --help)";
  }
  if (!missing_value.empty()) return missing_value;
  // parse_order() has an entry per value, in the order given, so problems come first to last.
  std::map<const CLI::Option*, std::size_t> seen;
  for (const CLI::Option* option : app.parse_order()) {
    const Binding& binding = parser_->bindings.at(option);
    const std::vector<std::string>& values = option->results();
    const std::size_t index = seen[option]++;
    if (index >= values.size()) continue;  // more entries than values: nothing left to read
    if (index == 1 && binding.kind == Kind::Flag) return binding.name + ": given more than once";
    if (index == 1 && binding.kind == Kind::Value) {
      return binding.name + ": given more than once ('" + values[0] + "', then '" + values[1] +
             "')";
    }
    const std::string problem = binding.store(values[index]);
    if (!problem.empty()) return binding.name + ": " + problem;
  }
  return {};
}

bool CommandLine::given(const std::string& name) const {
  return parser_->app.get_option(name)->count() > 0;
}

std::string required(const std::string& what) { return what + " is required (see --help)"; }

}  // namespace busboy::cli
