#pragma once
// Aerodynamic drag, the F_d of Eq. (1), as an ExternalForce (so the accelerometers feel it).
// The air turns with the Earth: the flow seen by a point r moving at v is
// v_rel = v - omega_E Z x r; the density is the Jacchia-Roberts model's (environment_model.hpp).
//
//  - bodies (environment.drag): F_i = -1/2 rho_i Cd_i A_i |v_rel,i| v_rel,i.
//  - segments (environment.tether_drag): a wire of diameter d feels only the flow across it
//    (the cross-flow principle), per unit length q = -1/2 rho Cd d |v_perp| v_perp with
//    v_perp = v_rel - (v_rel . u) u, u along the segment. The load on segment j (bodies j and
//    j+1, length L) goes half to each end, each half evaluated at its own end:
//    F_end = (L/2) q(rho_end, v_rel,end) -- the trapezoidal rule for the distributed load, and
//    the consistent nodal load of linear shape functions.
// Densities are computed once per body per evaluation and shared by both parts; once
// hold_environment has been called (the plant does at the start of every tick unless
// environment.density_update is `evaluation`), the densities of that state are used instead,
// until the next call: within one control period the density changes by about 1e-4 of itself
// (docs/physics.md, "Drag"). The floor of the model (a body below it) is then checked where
// a density is evaluated: at each tick's start.
//
// The beads of a tether with mass (core/bead_chain.hpp) take their density log-linearly
// between the tether's end bodies, rho = rho_a^(1-s) rho_b^s at the bead's place s along it:
// the atmosphere is exponential with a scale height that changes slowly with height, so over
// 10 km the log-density bends by ~(10 km)^2/8 x |dH/dh|/H^2 ~ 5e-4 (tested: the wires' drag
// within 1e-3 of a density evaluated at every bead, measured 1.1e-4), and 30 Jacchia-Roberts
// evaluations a tick are saved with 10 beads per segment.

#include <memory>
#include <vector>

#include "tecs/plant/environment_model.hpp"
#include "tecs/plant/external_force.hpp"

namespace tecs::plant {

struct BodyDragProperties {
  double drag_area_m2 = 0.0;  //!< Cd A [m^2]; 0: no drag on this body
  std::string name;           //!< for messages (a body below the atmosphere model's floor)
  bool bead = false;          //!< a tether bead: its density from the nearest bodies either side
};

struct SegmentDragProperties {
  double drag_diameter_m = 0.0;  //!< Cd d [m] of the wire; 0: no drag on this segment
};

class AerodynamicDrag final : public ExternalForce {
 public:
  //! One entry per body; `segments` empty when tether drag is off, else one per segment.
  AerodynamicDrag(std::shared_ptr<const EnvironmentModel> environment, std::vector<BodyDragProperties> bodies,
                  std::vector<SegmentDragProperties> segments);

  void add_forces(const ForceContext& context, std::span<Eigen::Vector3d> forces_N) const override;
  void hold_environment(const ForceContext& at_tick_start) override;
  std::string name() const override { return "aerodynamic_drag"; }

 private:
  //! The density at a body; a height below the model's floor is an error naming the body.
  double density_at(std::size_t body, const ForceContext& context) const;
  //! Whether body i feels drag at all (its own area, or a segment with a diameter next to it).
  bool needs_density(std::size_t body) const;
  //! Every body's density at `context` into `out`: the bodies' own, then the beads' between.
  void densities(const ForceContext& context, std::vector<double>& out) const;

  struct BeadPlace {
    std::size_t below = 0, above = 0;  //!< the nearest non-bead bodies either side
    double fraction = 0.0;             //!< s: 0 at `below`, 1 at `above`
  };
  std::vector<BeadPlace> bead_places_;  //!< per body (used for beads only)

  std::shared_ptr<const EnvironmentModel> environment_;
  std::vector<BodyDragProperties> bodies_;
  std::vector<SegmentDragProperties> segments_;
  mutable std::vector<double> density_scratch_;
  std::vector<double> held_density_;  //!< per body [kg/m^3]; empty: evaluated every time
  std::vector<double> next_density_;  //!< the hold being made [kg/m^3]
  mutable std::vector<Eigen::Vector3d> flow_scratch_;
};

}  // namespace tecs::plant
