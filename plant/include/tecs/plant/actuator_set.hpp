#pragma once
// The length actuators of the chain and the natural-length bookkeeping they drive.
//
//  - A reel on segment j pays out (+) or hauls in (-) its deployed length l_0,j.
//  - The crawler of body c (the elevator) moves along the tether made of segments c-1 (below)
//    and c (above): a displacement s up the tether adds s to l_0,c-1 and takes s from l_0,c,
//    so the tether's total natural length is untouched.
//
// l_0 (the natural length at the material's reference temperature) is known in closed form
// within a tick from the actuators' motion, so it is not an integrated state.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "tecs/core/scenario.hpp"
#include "tecs/plant/chain_model.hpp"
#include "tecs/plant/rate_actuator.hpp"

namespace tecs::plant {

//! Rate commands for one tick. Segments without a reel must be commanded 0.
struct ActuatorCommands {
  std::vector<double> reel_rate_m_per_s;  //!< per segment: + pays out [m/s]
  double crawler_rate_m_per_s = 0.0;      //!< + climbs away from the Earth [m/s]
};

//! Shortest natural length a segment may reach: the end of a reel's or crawler's travel [m].
inline constexpr double kMinimumNaturalLength_m = 1.0;

class ActuatorSet final : public NaturalLengthSource {
 public:
  ActuatorSet(const core::Scenario& scenario, std::vector<double> deployed_lengths_m);

  //! Checks the commands, starts every actuator's tick at t0_s. Throws (naming the tick and
  //! the segment) when a command is malformed, or when the motion would take a segment below
  //! kMinimumNaturalLength_m.
  void begin_tick(const ActuatorCommands& commands, double t0_s, double period_s, std::int64_t tick);
  //! Ends the tick: the deployed lengths and rates are those at t0 + period.
  void end_tick();

  void lengths_at(double t_s, std::span<double> lengths_m, std::span<double> rates_m_per_s) const override;

  std::size_t segment_count() const { return deployed_m_.size(); }
  const std::vector<double>& deployed_lengths_m() const { return deployed_m_; }
  const std::optional<RateActuator>& reel(std::size_t segment) const { return reels_[segment]; }
  const std::optional<RateActuator>& crawler() const { return crawler_; }
  std::optional<std::size_t> crawler_body() const { return crawler_body_; }
  //! Natural length travelled by the crawler up the tether since the start [m].
  double crawler_travel_m() const { return crawler_travel_m_; }
  ActuatorCommands zero_commands() const;
  //! Every actuator still (rate zero) and `commands` keeping them so: the natural lengths stay
  //! constant for as long as these commands hold.
  bool at_rest_under(const ActuatorCommands& commands) const;

 private:
  std::vector<double> deployed_m_;  //!< l_0 at the start of the tick [m]
  std::vector<std::optional<RateActuator>> reels_;
  std::optional<RateActuator> crawler_;
  std::optional<std::size_t> crawler_body_;
  double crawler_travel_m_ = 0.0;
  double tick_start_s_ = 0.0;
  double period_s_ = 0.0;
};

}  // namespace tecs::plant
