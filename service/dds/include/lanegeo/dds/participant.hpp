// A Fast DDS domain participant created from an XML profile, with RAII teardown.
// Every entity creation is checked; a failure throws DdsError naming the entity.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "lanegeo/dds/type_support.hpp"
#include "lanegeo/dds/wire_faults.hpp"

namespace lanegeo::dds {

/// A DDS set-up failure: the message names the entity and the reason.
struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
  /// Fast DDS XML profile file. Empty: defaultProfilePath().
  std::string profile_file;
  /// Participant profile inside that file (every lanegeo profile file defines it).
  std::string profile_name = "lanegeo_participant";
  std::uint32_t domain_id = 0;  // DDS domain (ROS_DOMAIN_ID)
  std::string name = "lanegeo"; // participant name seen by discovery tools
  /// Fault injection (tests and experiments only): none by default.
  WireFaults wire_faults;
  /// Applied to the profile's QoS just before the participant is created (tests: a
  /// capturing transport, another identity's security properties). Empty: none.
  std::function<void(eprosima::fastdds::dds::DomainParticipantQos&)> adjust_qos;
};

/// The loopback-only profile this build ships: $LANEGEO_DDS_PROFILE if set, else the
/// source tree's config/fastdds/loopback.xml, else /etc/lanegeo/fastdds/loopback.xml.
/// Throws DdsError when none exists: lanegeo never falls back to Fast DDS's default
/// (all interfaces, multicast) configuration silently.
std::string defaultProfilePath();

/// Loads `options.profile_file` (once per process and file) and returns the QoS of the
/// named participant profile, also made the factory's default participant QoS.
eprosima::fastdds::dds::DomainParticipantQos loadParticipantQos(const ParticipantOptions& options);

/// Makes participants of one process exchange data through their transport (UDP on
/// loopback) instead of Fast DDS's intra-process shortcut; call before creating them.
/// For self-tests and tests that must exercise the real wire path.
void disableIntraprocessDelivery();

/// Owns a DomainParticipant, one publisher, one subscriber, and the topics, writers and
/// readers created through it; the destructor deletes them all.
class Participant {
 public:
  /// `listener` gets the statuses of `mask` (and always the discovery callbacks). A
  /// participant listener with data_on_readers in its mask would take the readers' data
  /// callbacks: a discovery-only listener passes StatusMask::none().
  explicit Participant(const ParticipantOptions& options,
                       eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr,
                       const eprosima::fastdds::dds::StatusMask& mask = eprosima::fastdds::dds::StatusMask::all());
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& get() { return *participant_; }
  /// The XML profile the participant was created from.
  const std::string& profilePath() const { return profile_path_; }

  /// Registers the type `T` (a fastddsgen PubSubType) once and returns the topic `name`,
  /// created on first use. The type is registered guarded (type_support.hpp): a payload
  /// its deserialize would throw on is dropped as malformed.
  template <class T>
  eprosima::fastdds::dds::Topic& topic(const std::string& name) {
    return topicOf(name, []() -> eprosima::fastdds::dds::TopicDataType* { return new GuardedTypeSupport<T>(); });
  }

  eprosima::fastdds::dds::DataWriter& createWriter(
      eprosima::fastdds::dds::Topic& topic, const eprosima::fastdds::dds::DataWriterQos& qos,
      eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader& createReader(
      eprosima::fastdds::dds::Topic& topic, const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  /// Delete one entity (the fleet service retiring a vehicle). A topic goes only after
  /// every reader and writer on it.
  void deleteWriter(eprosima::fastdds::dds::DataWriter& writer);
  void deleteReader(eprosima::fastdds::dds::DataReader& reader);
  void deleteTopic(const std::string& name);

 private:
  using TypeFactory = eprosima::fastdds::dds::TopicDataType* (*)();
  eprosima::fastdds::dds::Topic& topicOf(const std::string& name, TypeFactory make_type);

  std::string profile_path_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace lanegeo::dds
