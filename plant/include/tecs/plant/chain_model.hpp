#pragma once
// Eq. (1) of the paper: N lumped masses joined by N-1 elastic, tension-only tether segments,
// under gravity that is not linearised (point mass + J2) and pluggable external forces.
//
// Formulation: the paper writes Eq. (1) in an orbiting frame (ORF) that rotates at the
// constant rate Omega of a circular reference orbit. This code integrates the same physics in
// the inertial frame (ECI) instead, and reports in the orbiting frame of the instantaneous
// centre of mass (CMRF). Why: with J2 and drag the real orbit drifts away from any fixed
// reference orbit (J2 turns the orbit plane by ~7 deg/day at 28.5 deg), so ORF coordinates
// grow and the fictitious terms -R0'' - 2 Omega x r' - Omega x (Omega x r) stop meaning "the
// local vertical"; in ECI there are no fictitious terms to get wrong, and the CMRF built from
// the CM's own r and v is always the true local vertical. Double precision at 6.8e6 m keeps
// positions to 1e-9 m, far below any stretch or deflection of interest (tension noise
// < 1e-8 N on a 10 km segment).
//
// State x = [r_0 .. r_{N-1}, v_0 .. v_{N-1}, T_0 .. T_{N-2}]: body positions and velocities
// (ECI, m and m/s, bodies lowest first), then one temperature per segment (K, segment j joins
// bodies j and j+1). Elements: r_i at 3i, v_i at 3(N + i), T_j at 6N + j; size 6N + N - 1.
//
//   r_i'' = g(r_i) + (1/m_i) (F_T,i + F_ext,i)                                     Eq. (1)
//   F_T on body j from segment j (to body j+1): +T_j u_j; on body j+1: -T_j u_j,
//   u_j = (r_{j+1} - r_j)/|r_{j+1} - r_j|,  T_j from tether_tension().
//   dT_j/dt from the segment heating model (Eq. 2, radiative_heating.hpp); 0 without one.
//   natural length l_n,j = l_0,j(t) (1 + CTE_j (T_j - T_ref,j))   (thermal, Eq. 2's effect)

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tecs/plant/external_force.hpp"
#include "tecs/plant/ode.hpp"
#include "tecs/plant/segment_heating.hpp"

namespace tecs::plant {

struct ChainBody {
  std::string name;
  double mass_kg = 0.0;  //!< [kg]
};

struct ChainSegment {
  std::string name;
  double axial_stiffness_N = 0.0;          //!< EA [N]
  double thermal_expansion_per_K = 0.0;    //!< CTE [1/K]
  double reference_temperature_K = 290.0;  //!< [K]
  double kelvin_voigt_time_s = 0.0;        //!< [s]
};

//! Where the natural lengths at reference temperature come from (reels, crawler).
class NaturalLengthSource {
 public:
  virtual ~NaturalLengthSource() = default;
  //! l_0 of every segment [m] and its rate [m/s] at sim time t_s.
  virtual void lengths_at(double t_s, std::span<double> lengths_m, std::span<double> rates_m_per_s) const = 0;
};

//! Everything the model computes at one (t, x), for the derivative and for measurements.
struct ChainEvaluation {
  std::vector<Eigen::Vector3d> gravity_m_per_s2;          //!< per body
  std::vector<Eigen::Vector3d> nongravitational_force_N;  //!< per body: tensions + external [N]
  std::vector<double> length_m;                           //!< per segment |r_{j+1} - r_j| [m]
  std::vector<double> length_rate_m_per_s;                //!< per segment [m/s]
  std::vector<double> deployed_length_m;                  //!< per segment l_0 (reference temperature) [m]
  std::vector<double> deployed_rate_m_per_s;              //!< per segment dl_0/dt [m/s]
  std::vector<double> natural_length_m;                   //!< per segment l_n (current temperature) [m]
  std::vector<double> tension_N;                          //!< per segment [N]
  std::vector<double> temperature_K;                      //!< per segment, from the state [K]
  std::vector<double> temperature_rate_K_per_s;           //!< per segment dT/dt [K/s]
};

class ChainModel final : public OdeSystem {
 public:
  ChainModel(std::vector<ChainBody> bodies, std::vector<ChainSegment> segments, bool with_j2);

  std::size_t body_count() const { return bodies_.size(); }
  std::size_t segment_count() const { return segments_.size(); }
  std::size_t state_size() const { return 6 * bodies_.size() + segments_.size(); }
  const std::vector<ChainBody>& bodies() const { return bodies_; }
  const std::vector<ChainSegment>& segments() const { return segments_; }
  bool with_j2() const { return with_j2_; }

  //! Must be set before the first derivative; not owned.
  void set_natural_length_source(const NaturalLengthSource* source) { lengths_ = source; }
  void add_external_force(std::unique_ptr<ExternalForce> force);
  //! The segments' heat balance; without one the temperatures stay at their initial values.
  void set_segment_heating(std::unique_ptr<SegmentHeating> heating);
  bool has_segment_heating() const { return heating_ != nullptr; }

  //! Every external force holds its slowly varying inputs at (t_s, x) until the next call
  //! (ExternalForce::hold_environment); the plant calls it at the start of each tick.
  void hold_environment(double t_s, const Eigen::VectorXd& x);

  void derivative(double t_s, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) const override;
  std::size_t position_elements() const override { return 3 * bodies_.size(); }
  void evaluate(double t_s, const Eigen::VectorXd& x, ChainEvaluation& out) const;

  Eigen::Vector3d position(const Eigen::VectorXd& x, std::size_t body) const { return x.segment<3>(static_cast<Eigen::Index>(3 * body)); }
  Eigen::Vector3d velocity(const Eigen::VectorXd& x, std::size_t body) const {
    return x.segment<3>(static_cast<Eigen::Index>(3 * (bodies_.size() + body)));
  }
  double temperature(const Eigen::VectorXd& x, std::size_t segment) const {
    return x[static_cast<Eigen::Index>(temperature_offset() + segment)];
  }
  //! Index of T_0 in the state vector (6N).
  std::size_t temperature_offset() const { return 6 * bodies_.size(); }
  //! State vector from positions and velocities (ECI) and segment temperatures [K].
  Eigen::VectorXd make_state(std::span<const Eigen::Vector3d> positions_m, std::span<const Eigen::Vector3d> velocities_m_per_s,
                             std::span<const double> temperatures_K) const;

 private:
  std::vector<ChainBody> bodies_;
  std::vector<ChainSegment> segments_;
  bool with_j2_;
  const NaturalLengthSource* lengths_ = nullptr;
  std::vector<std::unique_ptr<ExternalForce>> external_forces_;
  std::unique_ptr<SegmentHeating> heating_;
  mutable ChainEvaluation scratch_;
  //! The bodies' positions and velocities of state x into the scratch below.
  void load_bodies(const Eigen::VectorXd& x) const;
  mutable std::vector<Eigen::Vector3d> positions_scratch_, velocities_scratch_;
};

}  // namespace tecs::plant
