// Speed of the simulator: scenario generation end to end, and its parts on town-rural.
#include <benchmark/benchmark.h>

#include "lanegeo/sim/network_generator.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace {

void BM_Scenario(benchmark::State& state, const char* name) {
  for (auto _ : state) {
    auto drive = lanegeo::sim::simulateScenario(name, lanegeo::sim::kDefaultScenarioSeed);
    benchmark::DoNotOptimize(drive.detections.data());
    state.counters["frames"] = static_cast<double>(drive.groundtruth.size());
  }
  state.SetLabel(name);
}
BENCHMARK_CAPTURE(BM_Scenario, town_rural, "town-rural")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, urban, "urban")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, rural, "rural")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, motorway, "motorway")->Unit(benchmark::kMillisecond);

void BM_Network(benchmark::State& state) {
  const auto setup = lanegeo::sim::scenarioSetup("town-rural");
  for (auto _ : state) {
    auto net = lanegeo::sim::buildNetwork(setup.network, 1);
    benchmark::DoNotOptimize(net.map.markings.data());
  }
}
BENCHMARK(BM_Network)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
