#pragma once
// A pluggable non-gravitational force on the bodies of the chain (Eq. 1's F_d and the like):
// the environment models (drag, ...) implement it. Forces added here are felt by the
// accelerometers, unlike gravity.

#include <span>
#include <string>

#include <Eigen/Core>

namespace tecs::plant {

struct ForceContext {
  double time_s = 0.0;                                  //!< sim time [s]
  std::span<const Eigen::Vector3d> positions_m;         //!< ECI [m]
  std::span<const Eigen::Vector3d> velocities_m_per_s;  //!< ECI [m/s]
};

class ExternalForce {
 public:
  virtual ~ExternalForce() = default;
  //! Adds this model's force on each body [N, ECI] to forces_N.
  virtual void add_forces(const ForceContext& context, std::span<Eigen::Vector3d> forces_N) const = 0;
  //! The state at the start of a control tick: a model may evaluate its slowly varying inputs
  //! (the air density) here and hold them until the next call. Until it is called, nothing is
  //! held and every evaluation computes them afresh.
  virtual void hold_environment(const ForceContext& /*at_tick_start*/) {}
  virtual std::string name() const = 0;
};

}  // namespace tecs::plant
