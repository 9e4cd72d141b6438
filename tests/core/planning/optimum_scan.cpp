// optimum_scan: findOptimum and the consolidate policy against the tests' exhaustive search
// (exhaustive_reference.h) on random small tables, noise off, with the simple time model. It
// prints the gap distribution and every table where either is above the least time or where
// consolidate comes in below findOptimum, with its items to the bit and the reference's plan, so
// that a table it finds can become a test. A measurement, not a test: it passes or fails
// nothing, and exits 1 only on a bad command line.
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/value_readers.h"
#include "common/rng.h"
#include "gap_counts.h"
#include "random_tables.h"
#include "reference_comparison.h"

namespace {

using namespace busboy;

// The mixes of kinds (random_tables.h), one per draw in turn.
const std::map<std::string, std::vector<std::string>>& mixes() {
  static const std::map<std::string, std::vector<std::string>> all{
      {"loose", {"bfff", "bcff", "bbfff", "cbfcf", "bffff", "bccf", "bbcf"}},
      {"six", {"bfffff", "bbccff", "cccfff", "bbbfff", "bcffff"}},
      {"nested", {"Bccb", "Dffb", "Cfcb", "Bcfbc", "Dcbf"}}};
  return all;
}

struct Options {
  std::string mix = "loose";
  int tables = 1000;
  std::uint64_t seed = 1;
  double radius = 0.26;
};

constexpr const char* kHelp = R"(Usage: optimum_scan [options]

Checks findOptimum and the consolidate policy against an exhaustive search over every action
sequence the rules allow, on random tables (noise off, simple time model), and prints how far
each is above the least time, with every table where one of them is.

Options:
  --mix M       loose: 4 or 5 loose bowls, cups and forks (default); six: 6 of them;
                nested: 4 or 5 stacks, one of them a cup or fork lying in a bowl or cup
  --tables N    tables checked, those drawn with no overlap (default: 1000)
  --seed S      seed of the draws (default: 1)
  --radius R    items within R metres of the table's centre, 0.05 to 0.40 (default: 0.26)
  -h, --help    this text
)";

void printTable(const TableState& table, const test::ReferenceOptimum& reference) {
  for (const Stack& s : table.stacks()) {
    std::printf("   stack");
    for (const Item& it : s.items) std::printf(" %s %a %a %a", it.id.c_str(), it.x, it.y, it.theta);
    std::printf("\n");
  }
  for (const Action& a : reference.actions) std::printf("   %s\n", describe(a).c_str());
}

void printPlan(const char* what, const Plan& plan) {
  std::printf("   %s:\n", what);
  for (const PlanStep& step : plan.steps) std::printf("     %s\n", describe(step.action).c_str());
}

int scan(const Options& o) {
  const test::ReferenceChecker checker;
  const std::vector<std::string>& kinds = mixes().at(o.mix);
  Rng rng(o.seed);
  test::GapCounts optimum_gaps;
  test::GapCounts consolidate_gaps;
  int below = 0;
  int refused = 0;  // tables where the rules refuse a step of findOptimum's plans
  int skipped = 0;
  int done = 0;  // tables drawn with no overlap
  for (std::size_t draw = 0; done < o.tables; ++draw) {
    const std::optional<TableState> table =
        test::randomTable(rng, kinds[draw % kinds.size()], o.radius);
    if (!table) continue;
    if (++done % 100 == 0) std::fprintf(stderr, "optimum_scan: %d of %d tables\r", done, o.tables);
    std::optional<test::ReferenceComparison> c;
    try {
      c = checker.compare(*table, 400000);
    } catch (const std::runtime_error&) {
      ++skipped;  // the search's own limit: counted, not judged
      continue;
    }
    const double least = c->reference.expected_seconds;
    const double optimum = c->optimum.fastest.expected_seconds;
    const double run = c->consolidate.time_s;
    optimum_gaps.add(optimum, least);
    consolidate_gaps.add(run, least);
    below += run < optimum - 1e-6 ? 1 : 0;
    if (!c->optimum_refused.empty()) {
      ++refused;
      std::printf("draw %zu: the rules refuse findOptimum's plan at %s\n", draw,
                  c->optimum_refused.c_str());
      printTable(*table, c->reference);
      printPlan("findOptimum's fastest plan", c->optimum.fastest);
      printPlan("findOptimum's plan of the fewest trips", c->optimum.fewest_trips);
    }
    if (optimum > least + 1e-6 || run > least + 1e-6) {
      std::printf(
          "draw %zu: least %.4f s, findOptimum %.4f s (+%.3f%%), consolidate %.4f s (+%.3f%%)\n",
          draw, least, optimum, 100.0 * (optimum / least - 1.0), run, 100.0 * (run / least - 1.0));
      printTable(*table, c->reference);
    }
  }
  std::fprintf(stderr, "\n");
  std::printf("%d tables (mix %s, seed %llu, radius %.2f m), %d beyond the search's limit\n",
              o.tables - skipped, o.mix.c_str(), static_cast<unsigned long long>(o.seed), o.radius,
              skipped);
  std::printf("  findOptimum over the least time: %s\n", optimum_gaps.summary().c_str());
  std::printf("  consolidate over the least time: %s\n", consolidate_gaps.summary().c_str());
  std::printf("  consolidate below findOptimum: %d\n", below);
  std::printf("  findOptimum's plans refused by the rules: %d\n", refused);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  bool help = false;
  bool version = false;
  cli::CommandLine line(help, version);
  std::vector<std::string> names;
  for (const auto& [name, kinds] : mixes()) names.push_back(name);
  line.option("--mix", o.mix, cli::oneOf(names));
  line.option("--tables", o.tables, cli::count(1));
  line.option("--seed", o.seed, cli::seed());
  line.option("--radius", o.radius, cli::number(0.05, 0.40, "a radius from 0.05 to 0.40 m"));
  const std::string problem = line.parse(std::vector<std::string>(argv + 1, argv + argc));
  if (help || version) {
    std::cout << kHelp;
    return 0;
  }
  if (!problem.empty()) {
    std::cerr << "optimum_scan: " << problem << "\n";
    return 1;
  }
  try {
    return scan(o);
  } catch (const std::exception& e) {
    std::cerr << "optimum_scan: " << e.what() << "\n";
    return 1;
  }
}
