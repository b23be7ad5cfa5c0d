// libFuzzer target: the OSM XML (Lanelet2 / JOSM) map reader, io::loadMap with lanes, in
// both projections (map_fuzz.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "map_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lanegeo::fuzz::fuzzMapFile(lanegeo::fuzz::writeScratch("map.osm", data, size), lanegeo::io::MapFormat::Osm);
  return 0;
}
