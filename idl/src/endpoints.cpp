#include "tecs/dds/endpoints.hpp"

#include <dds/ddsc/dds_statistics.h>

namespace tecs::dds {

std::uint64_t writer_statistic(dds_entity_t writer, const char* name) {
  dds_statistics* stats = dds_create_statistics(writer);
  if (!stats) return 0;
  std::uint64_t value = 0;
  if (const dds_stat_keyvalue* kv = dds_lookup_statistic(stats, name)) {
    value = kv->kind == DDS_STAT_KIND_UINT64 ? kv->u.u64 : (kv->kind == DDS_STAT_KIND_UINT32 ? kv->u.u32 : 0);
  }
  dds_delete_statistics(stats);
  return value;
}

Entity create_publisher(const Domain& domain) {
  Qos qos(QosProfile::telemetry);
  qos.set_partition(domain.partition().c_str());
  return Entity(check(dds_create_publisher(domain.participant(), qos.get(), nullptr), "dds_create_publisher"));
}

Entity create_subscriber(const Domain& domain) {
  Qos qos(QosProfile::telemetry);
  qos.set_partition(domain.partition().c_str());
  return Entity(check(dds_create_subscriber(domain.participant(), qos.get(), nullptr), "dds_create_subscriber"));
}

WaitSet::WaitSet(const Domain& domain) : waitset_(check(dds_create_waitset(domain.participant()), "dds_create_waitset")) {}

void WaitSet::attach(dds_entity_t reader) {
  const dds_entity_t cond = check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition");
  conditions_.emplace_back(cond);
  check(dds_waitset_attach(waitset_.get(), cond, cond), "dds_waitset_attach");
}

bool WaitSet::wait(dds_duration_t timeout) const {
  return check(dds_waitset_wait(waitset_.get(), nullptr, 0, timeout), "dds_waitset_wait") > 0;
}

}  // namespace tecs::dds
