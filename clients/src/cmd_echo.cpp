// `lanegeo echo [pose|status|diagnostics]`: prints what a running lanegeo-service
// publishes, one line per sample (per status entry for diagnostics), until --count samples
// or --timeout-ms. Exit 0 when --count samples (or, with --count 0, any) arrived, else 1.
#include <iostream>

#include "commands.hpp"
#include "dds_print.hpp"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"

namespace lanegeo::cli {
namespace {

struct EchoOptions {
  std::string what = "pose";
  std::size_t count = 0;   // 0 = until the timeout
  int timeout_ms = 10000;
  DdsClientOptions dds;
};

template <class PubSubType, class Msg, class Format>
int echoTopic(const EchoOptions& o, const std::string& name,
              const eprosima::fastdds::dds::DataReaderQos& qos, Format format) {
  SampleInbox<Msg> inbox;  // outlives the participant (declared first)
  auto participant = makeClientParticipant(o.dds, "lanegeo_echo");
  participant->createReader(participant->topic<PubSubType>(serviceTopic(o.dds, name)), qos, &inbox);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o.timeout_ms);
  std::size_t printed = 0;
  while (o.count == 0 || printed < o.count) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !inbox.waitForCount(printed + 1, left)) break;
    for (const auto& e : inbox.entries(printed)) {
      if (o.count != 0 && printed >= o.count) break;
      std::cout << format(e.msg) << "\n" << std::flush;
      ++printed;
    }
  }
  const bool ok = o.count == 0 ? printed > 0 : printed >= o.count;
  if (!ok) {
    std::cerr << "lanegeo echo: " << printed << " " << o.what << " samples within "
              << o.timeout_ms << " ms\n";
  }
  return ok ? 0 : 1;
}

int runEcho(const EchoOptions& o) {
  if (o.what == "pose") {
    return echoTopic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType, PoseMsg>(
        o, dds::names::kPose, dds::readerQos(dds::Reliability::Reliable, 10), formatPose);
  }
  if (o.what == "status") {
    return echoTopic<lanegeo_msgs::msg::LocalizationStatusPubSubType, StatusMsg>(
        o, dds::names::kStatus, dds::readerQos(dds::Reliability::BestEffort, 5), formatStatus);
  }
  return echoTopic<diagnostic_msgs::msg::DiagnosticArrayPubSubType, DiagnosticsMsg>(
      o, dds::names::kDiagnostics, dds::readerQos(dds::Reliability::Reliable, 10),
      formatDiagnostics);
}

}  // namespace

void addEchoCommand(CLI::App& app) {
  auto o = std::make_shared<EchoOptions>();
  auto* cmd = app.add_subcommand("echo", "Print what a running lanegeo-service publishes");
  cmd->add_option("topic", o->what, "pose | status | diagnostics")
      ->check(CLI::IsMember({"pose", "status", "diagnostics"}))
      ->capture_default_str();
  cmd->add_option("--count", o->count, "Stop after this many samples (0: at the timeout)")
      ->capture_default_str();
  cmd->add_option("--timeout-ms", o->timeout_ms, "Stop after this long")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] { throw CliExit{runEcho(*o)}; });
}

}  // namespace lanegeo::cli
