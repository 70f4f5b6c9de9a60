#pragma once
// The control-authority topics between their C types (tecs.idl) and C++: who the plant applies
// (tecs/ControlAuthority, the plant writes it) and a request to change that
// (tecs/HandoverRequest, from `tecs swap` or an operator). The C types stay in the IDL mapping.

#include <cstdint>
#include <string>

#include "tecs/core/handover_reason.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::dds {

//! One tecs/ControlAuthority sample.
struct AuthorityChange {
  std::int64_t tick = 0;  //!< the first tick applied from `active`
  std::string active, previous;
  core::HandoverReason reason = core::HandoverReason::start;
  std::int64_t request_id = -1;  //!< of the request it answers, or -1
};
AuthorityChange from_msg(const tecs_msg_ControlAuthority& m);

//! A reader of tecs/ControlAuthority (an operator's: who is applied now).
class ControlAuthorityReader {
 public:
  explicit ControlAuthorityReader(const Domain& domain) : reader_(domain) {}
  //! each(const AuthorityChange&) for every sample come; returns how many.
  template <typename Each>
  int take(Each&& each) const {
    return reader_.take([&](const tecs_msg_ControlAuthority& m) { each(from_msg(m)); });
  }
  //! Writers matched: the plant (the one writer of tecs/ControlAuthority).
  std::uint32_t matched_writers() const { return reader_.matched_writers(); }

 private:
  Reader<tecs_msg_ControlAuthority> reader_;
};

//! The plant's tecs/ControlAuthority writer: each change written and sent at once.
class ControlAuthorityWriter {
 public:
  ControlAuthorityWriter(const Domain& domain, std::int64_t period_ns) : writer_(domain), period_ns_(period_ns) {}
  void write(std::int64_t tick, const std::string& active, const std::string& previous, core::HandoverReason reason,
             std::int64_t request_id) const;

 private:
  Writer<tecs_msg_ControlAuthority> writer_;
  std::int64_t period_ns_;
};

//! One tecs/HandoverRequest sample.
struct HandoverRequestSample {
  std::int64_t request_id = -1;
  std::string to_source;
  std::int64_t at_tick = -1;  //!< the first tick to apply it on; -1: the next tick the plant runs
};
HandoverRequestSample from_msg(const tecs_msg_HandoverRequest& m);

//! The plant's reader of tecs/HandoverRequest: every request kept until taken.
class HandoverRequestReader {
 public:
  explicit HandoverRequestReader(const Domain& domain) : reader_(domain) {}
  //! each(const HandoverRequestSample&) for every request come; returns how many.
  template <typename Each>
  int take(Each&& each) const {
    return reader_.take([&](const tecs_msg_HandoverRequest& m) { each(from_msg(m)); });
  }

 private:
  Reader<tecs_msg_HandoverRequest> reader_;
};

//! An operator's tecs/HandoverRequest writer.
class HandoverRequestWriter {
 public:
  explicit HandoverRequestWriter(const Domain& domain) : writer_(domain) {}
  //! Writes, sends and waits up to 5 s for the plant's acknowledgement.
  void write(const HandoverRequestSample& request) const;
  std::uint32_t matched_readers() const { return writer_.matched_readers(); }

 private:
  Writer<tecs_msg_HandoverRequest> writer_;
};

}  // namespace tecs::dds
