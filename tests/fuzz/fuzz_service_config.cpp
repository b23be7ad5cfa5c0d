// libFuzzer target: the service configuration (config/lanegeo.yaml: sections service, maps
// and localizer), service::loadServiceConfig, which includes io::localizerConfigFromYaml.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/service/service_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = lanegeo::fuzz::writeScratch("lanegeo.yaml", data, size);
  try {
    const lanegeo::service::ServiceConfig config = lanegeo::service::loadServiceConfig(path);
    (void)config;
  } catch (const lanegeo::io::IoError&) {
  }
  return 0;
}
