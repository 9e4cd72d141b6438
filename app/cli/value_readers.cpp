#include "cli/value_readers.h"

#include <algorithm>
#include <limits>
#include <set>

#include "cli/numbers.h"

namespace busboy::cli {

std::string expected(const std::string& what, const std::string& text) {
  return "expected " + what + ", got '" + text + "'";
}

std::string alternatives(std::span<const std::string> names) {
  std::string joined;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) joined += i + 1 == names.size() ? " or " : ", ";
    joined += names[i];
  }
  return joined;
}

Reader<std::string> anyText() {
  return [](const std::string& given) { return Reading<std::string>::accepted(given); };
}

Reader<int> wholeNumber(int least, int most, std::string what) {
  return [least, most, what = std::move(what)](const std::string& given) {
    int value = 0;
    if (!parseNumber(given, value) || value < least || value > most) {
      return Reading<int>::refused(expected(what, given));
    }
    return Reading<int>::accepted(value);
  };
}

Reader<int> count(int least) {
  return wholeNumber(least, std::numeric_limits<int>::max(),
                     "a whole number of at least " + std::to_string(least));
}

Reader<std::uint64_t> seed() {
  return [](const std::string& given) {
    std::uint64_t value = 0;
    if (!parseNumber(given, value))
      return Reading<std::uint64_t>::refused(expected("a non-negative whole number", given));
    return Reading<std::uint64_t>::accepted(value);
  };
}

Reader<double> number(double least, double most, std::string what) {
  return [least, most, what = std::move(what)](const std::string& given) {
    double value = 0.0;
    // Written so that NaN, which compares false with everything, is refused too.
    if (!parseNumber(given, value) || !(value >= least && value <= most)) {
      return Reading<double>::refused(expected(what, given));
    }
    return Reading<double>::accepted(value);
  };
}

Reader<double> seconds(int most_s) {
  return number(0.0, most_s, "seconds from 0 to " + std::to_string(most_s));
}

Reader<bool> onOff() {
  return [](const std::string& given) {
    if (given != "on" && given != "off")
      return Reading<bool>::refused(expected("on or off", given));
    return Reading<bool>::accepted(given == "on");
  };
}

Reader<std::string> oneOf(std::vector<std::string> names) {
  return [names = std::move(names)](const std::string& given) {
    if (std::find(names.begin(), names.end(), given) == names.end()) {
      return Reading<std::string>::refused(expected(alternatives(names), given));
    }
    return Reading<std::string>::accepted(given);
  };
}

Reader<Tier> tier() {
  return [](const std::string& given) {
    const auto found = parseTier(given);
    if (!found) {
      std::vector<std::string> names;
      for (const Tier t : allTiers()) names.emplace_back(toString(t));
      return Reading<Tier>::refused("unknown tier '" + given + "' (expected " +
                                    alternatives(names) + ")");
    }
    return Reading<Tier>::accepted(*found);
  };
}

Reader<std::vector<Tier>> tiers() {
  return [](const std::string& given) {
    using Tiers = std::vector<Tier>;
    if (given == "all")
      return Reading<Tiers>::accepted(Tiers(allTiers().begin(), allTiers().end()));
    Tiers found;
    for (const std::string& name : splitList(given)) {
      const auto t = parseTier(name);
      if (!t)
        return Reading<Tiers>::refused("unknown tier '" + name + "' (expected all or " +
                                       tierList() + ")");
      found.push_back(*t);
    }
    return Reading<Tiers>::accepted(std::move(found));
  };
}

Reader<std::vector<std::string>> distinctNames(std::string kind,
                                               std::span<const std::string_view> known) {
  std::vector<std::string> names(known.begin(), known.end());
  return [kind = std::move(kind), names = std::move(names)](const std::string& given) {
    using Names = std::vector<std::string>;
    Names found;
    std::set<std::string> seen;
    for (const std::string& name : splitList(given)) {
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        return Reading<Names>::refused("unknown " + kind + " '" + name + "' (expected " +
                                       alternatives(names) + ")");
      }
      if (!seen.insert(name).second)
        return Reading<Names>::refused("'" + name + "' is listed twice");
      found.push_back(name);
    }
    return Reading<Names>::accepted(std::move(found));
  };
}

}  // namespace busboy::cli
