// Speed of the RTDE package layer: parsing one typical output data package against its recipe
// (the issue asks for at most 1 us per parse, so a 500 Hz stream costs the console nothing), and
// the stream reader splitting a read into packages. Run: build/bin/bench_rtde
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "rtde/rtde_data_package.h"
#include "rtde/rtde_stream_reader.h"

namespace busboy {
namespace {

// The console's output recipe: state, joints, tool pose, modes and a few registers.
RtdeRecipePtr typicalRecipe() {
  return std::make_shared<const RtdeRecipe>(RtdeRecipe::outputs(
      1, {"timestamp", "actual_q", "actual_qd", "actual_TCP_pose", "robot_mode", "safety_mode",
          "runtime_state", "speed_scaling", "output_int_register_24", "output_int_register_25",
          "output_double_register_24", "output_bit_register_64"}));
}

Bytes typicalPackage(const RtdeRecipePtr& recipe) {
  RtdeDataPackage p(recipe);
  p.set("timestamp", 1234.568);
  p.set("actual_q", std::array<double, 6>{0.1, -1.57, 1.2, -1.2, -1.57, 0.3});
  p.set("actual_qd", std::array<double, 6>{0.01, 0.02, -0.03, 0.0, 0.0, 0.05});
  p.set("actual_TCP_pose", std::array<double, 6>{0.1, -0.4, 0.3, 3.14, 0.0, 0.0});
  p.set("robot_mode", std::int32_t{7});
  p.set("safety_mode", std::int32_t{1});
  p.set("runtime_state", std::uint32_t{2});
  p.set("speed_scaling", 0.3);
  p.set("output_int_register_24", std::int32_t{42});
  p.set("output_bit_register_64", true);
  return p.serialize();
}

void BM_ParseOutputDataPackage(benchmark::State& state) {
  const RtdeRecipePtr recipe = typicalRecipe();
  const Bytes bytes = typicalPackage(recipe);
  for (auto _ : state) {
    RtdeDataPackage p = RtdeDataPackage::parse(bytes, recipe);
    benchmark::DoNotOptimize(p.values().data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["package_bytes"] = static_cast<double>(bytes.size());
}

// Parse plus the reads a client does with it: joints and modes by name.
void BM_ParseAndReadFields(benchmark::State& state) {
  const RtdeRecipePtr recipe = typicalRecipe();
  const Bytes bytes = typicalPackage(recipe);
  for (auto _ : state) {
    const RtdeDataPackage p = RtdeDataPackage::parse(bytes, recipe);
    double q0 = p.getVector6d("actual_q")[0];
    std::int32_t mode = p.getInt32("safety_mode");
    benchmark::DoNotOptimize(q0);
    benchmark::DoNotOptimize(mode);
  }
}

// A socket read holding ten output packages, split by the stream reader.
void BM_StreamReaderTenPackages(benchmark::State& state) {
  const Bytes one = typicalPackage(typicalRecipe());
  Bytes ten;
  for (int i = 0; i < 10; ++i) ten.insert(ten.end(), one.begin(), one.end());
  RtdeStreamReader reader;
  for (auto _ : state) {
    reader.feed(ten);
    while (auto p = reader.next()) benchmark::DoNotOptimize(p->data());
  }
}

BENCHMARK(BM_ParseOutputDataPackage);
BENCHMARK(BM_ParseAndReadFields);
BENCHMARK(BM_StreamReaderTenPackages);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
