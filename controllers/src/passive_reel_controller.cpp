// "passive": the paper's passive alternative for the longitudinal dampers — "spring-dashpot
// systems in series with each tether segment" — emulated by the reels. Each actuated segment
// gets a Kelvin unit (spring k_d parallel to dashpot c) in series with the tether; the unit's
// extension delta is the natural length the reel has paid out:
//
//   T - T_0 = k_d delta + c delta',   reel rate = delta'
//
// with T_0 the tension at activation. The unit is fixed at the initial configuration (no
// gains that follow the elevator): k_d = k = EA/l_0 and c = 2^(1/4) k / w, which puts the
// unit's break frequency at the geometric mean of the mode's two limits (w/sqrt(2) with a free
// dashpot, w with a locked one), where a series damper of this stiffness damps most (about
// 17 % of critical). No Coriolis damping: a passive unit cannot see the libration.
#include <algorithm>
#include <cmath>

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/controllers/longitudinal_damper.hpp"
#include "tecs/controllers/rate_allocation.hpp"
#include "tecs/controllers/reel_controller.hpp"

namespace tecs::controllers {

namespace {

class PassiveReelController final : public ReelController {
 public:
  std::string name() const override { return "passive"; }

 protected:
  void on_configure_law(const core::Scenario& scenario) override {
    chain_ = chain_parameters(scenario);
    segment_rates_m_per_s_.assign(chain_.segment_count(), 0.0);
    size_rates(allocated_, chain_);
  }

  void on_activate_law(const core::SensorFrame& first) override {
    const std::size_t s = chain_.segment_count();
    preload_N_.resize(s);
    stiffness_N_per_m_.resize(s);
    dashpot_N_s_per_m_.resize(s);
    extension_m_.assign(s, 0.0);
    for (std::size_t j = 0; j < s; ++j) {
      const auto& seg = first.segments[j];
      preload_N_[j] = seg.tension_N;
      stiffness_N_per_m_[j] = chain_.axial_stiffness_N[j] / seg.deployed_length_m;
      const double w = longitudinal_frequency(chain_.axial_stiffness_N[j], seg.deployed_length_m, chain_.reduced_mass_kg(j));
      dashpot_N_s_per_m_[j] = std::pow(2.0, 0.25) * stiffness_N_per_m_[j] / w;
    }
  }

  void on_update(double period_s, const core::SensorFrame& f, std::span<const double>, core::ActuatorCommand& cmd) override {
    std::vector<double>& segment_rates = segment_rates_m_per_s_;
    std::fill(segment_rates.begin(), segment_rates.end(), 0.0);
    for (std::size_t j = 0; j < chain_.segment_count(); ++j) {
      if (!segment_is_actuated(j, chain_)) continue;
      const double rate = (f.segments[j].tension_N - preload_N_[j] - stiffness_N_per_m_[j] * extension_m_[j]) / dashpot_N_s_per_m_[j];
      extension_m_[j] += rate * period_s;
      segment_rates[j] = rate;
    }
    allocate_rates(segment_rates, chain_, allocated_);
    std::copy(allocated_.reel_rate_m_per_s.begin(), allocated_.reel_rate_m_per_s.end(), cmd.reel_rate_m_per_s.begin());
    cmd.crawler_rate_m_per_s = allocated_.crawler_rate_m_per_s;
  }

 private:
  ChainParameters chain_;
  std::vector<double> preload_N_, stiffness_N_per_m_, dashpot_N_s_per_m_, extension_m_;
  std::vector<double> segment_rates_m_per_s_;  // workspace
  ActuatorRates allocated_;                    // workspace
};

class NoReelController final : public ReelController {
 public:
  std::string name() const override { return "none"; }

 protected:
  void on_configure_law(const core::Scenario&) override {}
  void on_activate_law(const core::SensorFrame&) override {}
  // No corrections: the command is the guidance's feed-forward alone.
  void on_update(double, const core::SensorFrame&, std::span<const double>, core::ActuatorCommand&) override {}
};

}  // namespace

std::unique_ptr<ReelController> make_passive_reel_controller() { return std::make_unique<PassiveReelController>(); }
std::unique_ptr<ReelController> make_no_reel_controller() { return std::make_unique<NoReelController>(); }

}  // namespace tecs::controllers
