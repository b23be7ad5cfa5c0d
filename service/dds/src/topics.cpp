#include "lanegeo/dds/topics.hpp"

#include <cctype>
#include <stdexcept>

namespace lanegeo::dds {

namespace fdds = eprosima::fastdds::dds;

std::string normaliseNamespace(const std::string& ns) {
  if (ns.empty() || ns == "/") return "";
  std::string out;
  std::string token;
  auto bad = [&ns](const std::string& why) {
    return std::invalid_argument("namespace '" + ns + "': " + why);
  };
  const std::string body = ns.front() == '/' ? ns.substr(1) : ns;
  for (std::size_t i = 0; i <= body.size(); ++i) {
    if (i == body.size() || body[i] == '/') {
      if (token.empty()) throw bad("empty token (double or trailing '/')");
      if (std::isdigit(static_cast<unsigned char>(token[0])) != 0) {
        throw bad("token '" + token + "' starts with a digit");
      }
      out += "/" + token;
      token.clear();
      continue;
    }
    const char c = body[i];
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') {
      throw bad(std::string("character '") + c + "' is not allowed");
    }
    token += c;
  }
  return out;
}

std::string topicName(const std::string& ns, const std::string& name) {
  if (!name.empty() && name.front() == '/') return "rt" + name;
  return "rt" + ns + "/" + name;
}

std::string requestTopicName(const std::string& ns, const std::string& service) {
  return "rq" + ns + "/" + service + "Request";
}

std::string replyTopicName(const std::string& ns, const std::string& service) {
  return "rr" + ns + "/" + service + "Reply";
}

namespace {

/// What readers and writers of the interface share: reliability, KEEP_LAST depth,
/// VOLATILE, and rmw_fastrtps's realloc memory policy (unbounded sequences of any size).
template <class Qos>
Qos interfaceQos(Qos q, Reliability reliability, int depth) {
  q.reliability().kind = reliability == Reliability::Reliable ? fdds::RELIABLE_RELIABILITY_QOS
                                                              : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return q;
}

}  // namespace

fdds::DataReaderQos readerQos(Reliability reliability, int depth) {
  return interfaceQos(fdds::DataReaderQos(fdds::DATAREADER_QOS_DEFAULT), reliability, depth);
}

fdds::DataWriterQos writerQos(Reliability reliability, int depth, PublishMode mode) {
  fdds::DataWriterQos q =
      interfaceQos(fdds::DataWriterQos(fdds::DATAWRITER_QOS_DEFAULT), reliability, depth);
  // Large samples (thousands of points) are fragmented; asynchronous publication keeps
  // write() from blocking the caller on the socket (topics.hpp, PublishMode).
  q.publish_mode().kind = mode == PublishMode::Synchronous ? fdds::SYNCHRONOUS_PUBLISH_MODE
                                                           : fdds::ASYNCHRONOUS_PUBLISH_MODE;
  return q;
}

}  // namespace lanegeo::dds
