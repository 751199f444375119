#include <cstdio>
#include <sstream>
#include <string>

#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

const char* type_name(TopicType type) noexcept { return descriptor(type)->m_typename; }

std::string qos_text(TopicQos qos) {
  const QosProfile p = qos_profile(qos);
  return std::string(p.reliable ? "reliable" : "best effort") + ", keep last " +
         std::to_string(p.history_depth) + ", " + (p.transient_local ? "transient-local" : "volatile");
}

std::string rate_text(TopicRate rate, double publish_rate_hz) {
  switch (rate) {
    case TopicRate::kPeriodic: {
      std::ostringstream os;
      os << "the task's `rate` (default " << publish_rate_hz << " Hz)";
      return os.str();
    }
    case TopicRate::kOnce:
      return "once, at start";
    case TopicRate::kSender:
      return "the sender's";
  }
  return "";
}

std::string topics_text(bool markdown, double publish_rate_hz) {
  std::ostringstream os;
  if (markdown) {
    os << "| key | topic | type | dir | QoS | rate | content (units) |\n"
          "|---|---|---|---|---|---|---|\n";
  } else {
    char line[128];
    std::snprintf(line, sizeof line, "%-16s %-26s %-4s %-38s %s\n", "key", "topic", "dir", "type", "QoS");
    os << line;
  }
  for (const TopicInfo& t : kTopics) {
    const char* dir = t.direction == Direction::kOut ? "out" : "in";
    if (markdown) {
      os << "| `" << t.key << "` | `" << t.name << "` | `" << type_name(t.type) << "` | " << dir << " | "
         << qos_text(t.qos) << " | " << rate_text(t.rate, publish_rate_hz) << " | " << t.content << " |\n";
    } else {
      char line[256];
      std::snprintf(line, sizeof line, "%-16.*s %-26.*s %-4s %-38s %s\n", static_cast<int>(t.key.size()),
                    t.key.data(), static_cast<int>(t.name.size()), t.name.data(), dir, type_name(t.type),
                    qos_text(t.qos).c_str());
      os << line;
    }
  }
  return os.str();
}

}  // namespace vmsim::dds
