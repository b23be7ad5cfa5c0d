#include "lanegeo/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>

namespace lanegeo::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

std::string defaultProfilePath() {
  if (const char* env = std::getenv("LANEGEO_DDS_PROFILE"); env != nullptr && *env != '\0') {
    if (!fileExists(env)) {
      throw DdsError("LANEGEO_DDS_PROFILE=" + std::string(env) + ": no such readable file");
    }
    return env;
  }
  const std::string candidates[] = {LANEGEO_SOURCE_PROFILE, "/etc/lanegeo/fastdds/loopback.xml"};
  for (const auto& c : candidates) {
    if (fileExists(c)) return c;
  }
  throw DdsError("no DDS profile: set --dds-profile or LANEGEO_DDS_PROFILE (looked for " +
                 candidates[0] + " and " + candidates[1] + ")");
}

fdds::DomainParticipantQos loadParticipantQos(const ParticipantOptions& options) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  const std::string path =
      options.profile_file.empty() ? defaultProfilePath() : options.profile_file;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(path) == 0) {
    if (!fileExists(path)) throw DdsError("DDS profile " + path + ": no such readable file");
    // load_profiles() first: it reads Fast DDS's own default file (if any) and would
    // otherwise run later, at the first participant, and reset the default QoS.
    factory->load_profiles();
    if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("DDS profile " + path + ": Fast DDS rejected the XML (see its log)");
    }
    loaded.insert(path);
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile_name, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("DDS profile " + path + ": no participant profile named '" +
                   options.profile_name + "'");
  }
  // Explicit QoS for our participants, and the default for anything else in-process.
  factory->set_default_participant_qos(qos);
  return qos;
}

void disableIntraprocessDelivery() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

Participant::Participant(const ParticipantOptions& options,
                         fdds::DomainParticipantListener* listener, const fdds::StatusMask& mask)
    : profile_path_(options.profile_file.empty() ? defaultProfilePath() : options.profile_file) {
  ParticipantOptions resolved = options;
  resolved.profile_file = profile_path_;
  fdds::DomainParticipantQos qos = loadParticipantQos(resolved);
  qos.name(options.name);
  applyWireFaults(qos, options.wire_faults);
  if (options.adjust_qos) options.adjust_qos(qos);
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
      options.domain_id, qos, listener, mask);
  if (participant_ == nullptr) {
    throw DdsError("participant '" + options.name + "' (domain " +
                   std::to_string(options.domain_id) + ", profile " + profile_path_ +
                   "): creation failed");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw DdsError("participant '" + options.name + "': publisher/subscriber creation failed");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic& Participant::topicOf(const std::string& name, TypeFactory make_type) {
  if (auto it = topics_.find(name); it != topics_.end()) return *it->second;
  fdds::TypeSupport type(make_type());
  const std::string type_name = type.get_type_name();
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type_name).empty()) {
    throw DdsError("type " + type_name + ": registration failed");
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("topic " + name + " (" + type_name + "): creation failed");
  }
  topics_[name] = topic;
  return *topic;
}

fdds::DataWriter& Participant::createWriter(fdds::Topic& topic, const fdds::DataWriterQos& qos,
                                            fdds::DataWriterListener* listener) {
  fdds::DataWriter* writer = publisher_->create_datawriter(&topic, qos, listener);
  if (writer == nullptr) throw DdsError("writer on " + topic.get_name() + ": creation failed");
  return *writer;
}

fdds::DataReader& Participant::createReader(fdds::Topic& topic, const fdds::DataReaderQos& qos,
                                            fdds::DataReaderListener* listener) {
  fdds::DataReader* reader = subscriber_->create_datareader(&topic, qos, listener);
  if (reader == nullptr) throw DdsError("reader on " + topic.get_name() + ": creation failed");
  return *reader;
}

void Participant::deleteWriter(fdds::DataWriter& writer) { publisher_->delete_datawriter(&writer); }

void Participant::deleteReader(fdds::DataReader& reader) { subscriber_->delete_datareader(&reader); }

void Participant::deleteTopic(const std::string& name) {
  const auto it = topics_.find(name);
  if (it == topics_.end()) return;
  participant_->delete_topic(it->second);
  topics_.erase(it);
}

}  // namespace lanegeo::dds
