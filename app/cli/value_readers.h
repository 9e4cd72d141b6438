// Readers of option values shared by the command-line tools: each turns an option's text into
// its value or says what is wrong with it. The wording lives here, once, so the same kind of
// value gets the same message in every tool; CommandLine (cli/command_line.h) puts the option's
// name in front ("--scenes: expected a whole number of at least 1, got '0'").
//
// Numbers are read here rather than by CLI11: its conversions take "010" as octal and wrap "-1"
// round to a huge unsigned seed, and the tools want the whole text to be a plain decimal number.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/lists.h"
#include "scenario/tiers.h"

namespace busboy::cli {

// One value read from the command line: the value, or what is wrong with the text.
template <typename T>
struct Reading {
  std::optional<T> value;
  std::string problem;  // worded to follow "OPTION: "; empty when there is a value

  static Reading accepted(T v) { return Reading{std::move(v), {}}; }
  static Reading refused(std::string why) { return Reading{std::nullopt, std::move(why)}; }
};

template <typename T>
using Reader = std::function<Reading<T>(const std::string& text)>;

// "expected WHAT, got 'TEXT'": how every reader words a value that is not what it should be.
std::string expected(const std::string& what, const std::string& text);
// {"a", "b", "c"} -> "a, b or c"; the choices an option offers, as its messages list them.
std::string alternatives(std::span<const std::string> names);

// Any text, as given: file and folder names.
Reader<std::string> anyText();
// A whole number from `least` to `most`; `what` describes it in the message ("a number of frames").
Reader<int> wholeNumber(int least, int most, std::string what);
// A whole number of at least `least`: scenes, threads.
Reader<int> count(int least);
// A seed: any non-negative whole number that fits 64 bits.
Reader<std::uint64_t> seed();
// A number from `least` to `most` (not NaN); `what` describes it ("an opening from 0 to 0.085 m").
Reader<double> number(double least, double most, std::string what);
// Seconds from 0 to `most_s`: delays and penalties.
Reader<double> seconds(int most_s);
// on or off, as true or false.
Reader<bool> onOff();
// One of `names`, as written.
Reader<std::string> oneOf(std::vector<std::string> names);
// One tier by name: the paper's or the banquet.
Reader<Tier> tier();
// "all" (the paper's tiers) or tiers by name, comma-separated.
Reader<std::vector<Tier>> tiers();
// Names from `known`, comma-separated, none twice; `kind` names one in the message ("policy").
Reader<std::vector<std::string>> distinctNames(std::string kind,
                                               std::span<const std::string_view> known);

// Comma-separated items, each read by `item`; the message names the item at fault.
template <typename T>
Reader<std::vector<T>> listOf(Reader<T> item) {
  return [item = std::move(item)](const std::string& given) {
    std::vector<T> values;
    for (const std::string& part : splitList(given)) {
      Reading<T> read = item(part);
      if (!read.value) return Reading<std::vector<T>>::refused(std::move(read.problem));
      values.push_back(std::move(*read.value));
    }
    return Reading<std::vector<T>>::accepted(std::move(values));
  };
}

}  // namespace busboy::cli
