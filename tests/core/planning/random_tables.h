// Random small tables for the checks against the exhaustive reference (exhaustive_reference.h):
// items of given kinds at random places within a radius of the table's centre and at random
// angles. Shared by the tests and the optimum_scan tool, so that a table the tool reports can be
// drawn again by its seed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/rng.h"
#include "model/table_state.h"

namespace busboy::test {

// One draw: a stack for each letter of `kinds`, 'b' a bowl, 'c' a cup, 'f' a fork, and lying in
// the first item of its stack 'B' a cup in a bowl, 'C' a fork in a cup, 'D' a fork in a bowl;
// within `radius` metres of the centre. nullopt when two stacks overlap. Throws
// std::invalid_argument for any other letter.
std::optional<TableState> randomTable(Rng& rng, const std::string& kinds, double radius);

// `count` draws from `seed` that have no overlap.
std::vector<TableState> randomTables(std::uint64_t seed, std::size_t count,
                                     const std::string& kinds, double radius);

}  // namespace busboy::test
