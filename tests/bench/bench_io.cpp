// lanegeo_bench_io: map loading speed and memory (Google Benchmark).
//   BM_LoadKarlsruhe    the shared Lanelet2 example map (target <= 30 ms)
//   BM_Load1000kmMap    a generated network with 1000 km of lane markings, written as local
//                       OSM XML into a temp dir (target <= 3 s, <= 300 MB resident)
// Peak RSS is read from /proc/self/status (VmHWM) after the peak was reset through
// /proc/self/clear_refs, so generating and writing the file does not count.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/io/map_writer.hpp"

namespace {

using lanegeo::core::MarkingType;
using lanegeo::core::Polyline2;
using lanegeo::io::Lane;
using lanegeo::io::MapData;
using lanegeo::io::Projection;

std::string dataDir() {
  if (const char* env = std::getenv("LANEGEO_DATA_DIR")) return env;
  return LANEGEO_BENCH_DATA_DIR;
}

double statusKb(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line)) {
    if (line.compare(0, prefix.size(), prefix) == 0) return std::atof(line.c_str() + prefix.size());
  }
  return -1.0;
}

bool resetPeakRss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return !clear.fail();
}

/// 100 roads of 2 km, 2 lanes per direction (5 markings: solid edges and centre, dashed
/// dividers), vertices every 2 m (the simulator's point step) on a gentle S-curve; markings
/// and lanelets split every 200 m like a Lanelet2 map. 100 x 5 x 2 km = 1000 km of markings.
MapData generatedNetwork() {
  constexpr int kRoads = 100, kPieces = 10, kPointsPerPiece = 101;  // 200 m at 2 m
  constexpr double kStep = 2.0, kLaneWidth = 3.5;
  const double offsets[5] = {2 * kLaneWidth, kLaneWidth, 0.0, -kLaneWidth, -2 * kLaneWidth};
  const MarkingType types[5] = {MarkingType::Solid, MarkingType::Dashed, MarkingType::Solid,
                                MarkingType::Dashed, MarkingType::Solid};
  MapData map;
  std::uint64_t marking_id = 1, lane_id = 1;
  for (int road = 0; road < kRoads; ++road) {
    const double y0 = 60.0 * road;
    for (int piece = 0; piece < kPieces; ++piece) {
      Polyline2 lines[5];
      for (int k = 0; k < kPointsPerPiece; ++k) {
        const double s = (piece * (kPointsPerPiece - 1) + k) * kStep;
        const double y = y0 + 15.0 * std::sin(s / 300.0), slope = 0.05 * std::cos(s / 300.0);
        const double nx = -slope / std::sqrt(1 + slope * slope), ny = 1 / std::sqrt(1 + slope * slope);
        for (int m = 0; m < 5; ++m) lines[m].emplace_back(s + offsets[m] * nx, y + offsets[m] * ny);
      }
      for (int m = 0; m < 5; ++m) map.markings.push_back({marking_id++, types[m], lines[m]});
      for (int lane = 0; lane < 4; ++lane) {  // lanes 0, 1 run west (reversed), 2, 3 east
        Lane l;
        l.id = lane_id++;
        const bool east = lane >= 2;
        l.left = east ? lines[lane] : Polyline2(lines[lane + 1].rbegin(), lines[lane + 1].rend());
        l.right = east ? lines[lane + 1] : Polyline2(lines[lane].rbegin(), lines[lane].rend());
        for (std::size_t k = 0; k < l.left.size(); ++k) l.centre.push_back((l.left[k] + l.right[k]) / 2);
        map.lanes.push_back(std::move(l));
      }
    }
  }
  return map;
}

std::filesystem::path g_generated_dir;  // removed at exit when set

const std::string& generatedMapPath() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("lanegeo_bench_io_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    g_generated_dir = dir;
    const std::string file = (dir / "network_1000km.osm").string();
    lanegeo::io::writeMap(file, generatedNetwork(), {{Projection::Type::Local, {49.0, 8.4}}, {}});
    return file;
  }();
  return path;
}

void BM_LoadKarlsruhe(benchmark::State& state) {
  const std::string path = dataDir() + "/karlsruhe_lanelet2_mapping_example.osm";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared map not found: " + path + " (set LANEGEO_DATA_DIR)").c_str());
    return;
  }
  lanegeo::io::MapLoadOptions options;
  options.projection = {Projection::Type::Utm, {49.0, 8.4}};
  std::size_t markings = 0, lanes = 0;
  for (auto _ : state) {
    const MapData map = lanegeo::io::loadMap(path, options);
    markings = map.markings.size();
    lanes = map.lanes.size();
    benchmark::DoNotOptimize(markings);
  }
  state.counters["markings"] = static_cast<double>(markings);
  state.counters["lanes"] = static_cast<double>(lanes);
}
BENCHMARK(BM_LoadKarlsruhe)->Unit(benchmark::kMillisecond);

void BM_Load1000kmMap(benchmark::State& state) {
  const std::string& path = generatedMapPath();
  lanegeo::io::MapLoadOptions options;
  options.projection = {Projection::Type::Local, {49.0, 8.4}};
  const bool reset = resetPeakRss();
  const double rss_before_kb = statusKb("VmRSS");
  double marking_km = 0.0;
  std::size_t lanes = 0;
  for (auto _ : state) {
    const MapData map = lanegeo::io::loadMap(path, options);
    lanes = map.lanes.size();
    marking_km = 0.0;
    for (const auto& m : map.markings) {
      for (std::size_t i = 1; i < m.points.size(); ++i) marking_km += (m.points[i] - m.points[i - 1]).norm() / 1000.0;
    }
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["marking_km"] = marking_km;
  state.counters["lanes"] = static_cast<double>(lanes);
  state.counters["rss_before_MB"] = rss_before_kb / 1024.0;
  state.counters["peak_rss_MB"] = statusKb("VmHWM") / 1024.0;
  state.counters["peak_reset"] = reset ? 1.0 : 0.0;
}
BENCHMARK(BM_Load1000kmMap)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  if (!g_generated_dir.empty()) std::filesystem::remove_all(g_generated_dir, ec);
  return 0;
}
