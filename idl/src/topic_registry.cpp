#include "tecs/dds/topic_registry.hpp"

#include <stdexcept>

#include "idl_text.hpp"
#include "tecs/dds/topics.hpp"

namespace tecs::dds {

namespace {
template <typename T>
TopicInfo info_of() {
  const std::string name = TopicTraits<T>::name;
  std::string type = TopicTraits<T>::descriptor()->m_typename;  // "tecs::msg::X"
  return {name, type, TopicTraits<T>::descriptor(), TopicTraits<T>::profile, TopicTraits<T>::cadence};
}
}  // namespace

const std::vector<TopicInfo>& all_topics() {
#define TECS_TOPIC_INFO(TYPE, NAME, PROFILE, CADENCE) info_of<TYPE>(),
  static const std::vector<TopicInfo> topics = {TECS_TOPICS(TECS_TOPIC_INFO)};
#undef TECS_TOPIC_INFO
  return topics;
}

const TopicInfo* find_topic(std::string_view name) {
  for (const auto& t : all_topics()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const TopicInfo& topic_info(std::string_view name) {
  if (const TopicInfo* t = find_topic(name)) return *t;
  throw std::invalid_argument(std::string(name) + ": not a TECS topic");
}

const std::string& idl_text() {
  static const std::string text(kTecsIdlText);
  return text;
}

}  // namespace tecs::dds
