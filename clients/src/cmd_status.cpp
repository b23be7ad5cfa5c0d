// `lanegeo status`: reads one lanegeo/status sample of a running lanegeo-service and
// prints its state. Exit 0 INITIALIZING/TRACKING/DEGRADED, 1 LOST, 2 nothing within the
// timeout (the container HEALTHCHECK).
#include <iostream>

#include "commands.hpp"
#include "dds_print.hpp"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"

namespace lanegeo::cli {
namespace {

struct StatusOptions {
  int timeout_ms = 5000;
  DdsClientOptions dds;
};

int runStatus(const StatusOptions& o) {
  SampleInbox<StatusMsg> inbox;  // outlives the participant
  auto participant = makeClientParticipant(o.dds, "lanegeo_status");
  participant->createReader(
      participant->topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(
          serviceTopic(o.dds, dds::names::kStatus)),
      dds::readerQos(dds::Reliability::BestEffort, 5), &inbox);
  if (!inbox.waitForCount(1, std::chrono::milliseconds(o.timeout_ms))) {
    std::cout << "NO_STATUS: nothing on " << serviceTopic(o.dds, dds::names::kStatus)
              << " within " << o.timeout_ms << " ms\n";
    return 2;
  }
  const StatusMsg status = inbox.entries().front().msg;
  std::cout << localizationStateName(status.state());
  if (!status.reason().empty()) std::cout << ": " << status.reason();
  std::cout << "\n";
  namespace c = lanegeo_msgs::msg::LocalizationStatus_Constants;
  return status.state() == c::LOST ? 1 : 0;
}

}  // namespace

void addStatusCommand(CLI::App& app) {
  auto o = std::make_shared<StatusOptions>();
  auto* cmd = app.add_subcommand(
      "status", "State of a running lanegeo-service (exit 0 ok, 1 LOST, 2 no answer)");
  cmd->add_option("--timeout-ms", o->timeout_ms, "Wait this long for a status sample")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] { throw CliExit{runStatus(*o)}; });
}

}  // namespace lanegeo::cli
