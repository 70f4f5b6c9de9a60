#include "tecs/dds/authority_codec.hpp"

namespace tecs::dds {

namespace {

tecs_msg_HandoverReason to_msg(core::HandoverReason r) {
  switch (r) {
    case core::HandoverReason::start:
      return tecs_msg_HANDOVER_START;
    case core::HandoverReason::requested:
      return tecs_msg_HANDOVER_REQUESTED;
    case core::HandoverReason::failover:
      return tecs_msg_HANDOVER_FAILOVER;
    case core::HandoverReason::reverted:
      break;
  }
  return tecs_msg_HANDOVER_REVERTED;
}

core::HandoverReason from_msg(tecs_msg_HandoverReason r) {
  switch (r) {
    case tecs_msg_HANDOVER_START:
      return core::HandoverReason::start;
    case tecs_msg_HANDOVER_REQUESTED:
      return core::HandoverReason::requested;
    case tecs_msg_HANDOVER_FAILOVER:
      return core::HandoverReason::failover;
    default:
      return core::HandoverReason::reverted;
  }
}

std::string text(const char* s) { return s ? s : ""; }

}  // namespace

AuthorityChange from_msg(const tecs_msg_ControlAuthority& m) {
  return {m.stamp.tick, text(m.active_source), text(m.previous_source), from_msg(m.reason), m.request_id};
}

void ControlAuthorityWriter::write(std::int64_t tick, const std::string& active, const std::string& previous, core::HandoverReason reason,
                                   std::int64_t request_id) const {
  writer_.write({.stamp = {.tick = tick, .time_ns = tick * period_ns_},
                 .active_source = const_cast<char*>(active.c_str()),
                 .previous_source = const_cast<char*>(previous.c_str()),
                 .reason = to_msg(reason),
                 .request_id = request_id});
  writer_.flush();
}

HandoverRequestSample from_msg(const tecs_msg_HandoverRequest& m) { return {m.request_id, text(m.to_source), m.at_tick}; }

void HandoverRequestWriter::write(const HandoverRequestSample& r) const {
  writer_.write({.stamp = {.tick = r.at_tick, .time_ns = 0},
                 .request_id = r.request_id,
                 .to_source = const_cast<char*>(r.to_source.c_str()),
                 .at_tick = r.at_tick});
  writer_.flush();
  writer_.wait_for_acks(5.0);
}

}  // namespace tecs::dds
