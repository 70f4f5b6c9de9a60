// The paper's crawl (1 km -> 5 km from t = 1000 s, alpha 1e-3, gamma 4, chi 0.2, sigma 1 m),
// closed loop in process with the paper's controllers, J2 on, drag and thermal off.
#include <gtest/gtest.h>

#include <cmath>

#include "test_systems.hpp"
#include "tecs/core/constants.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/loop/closed_loop.hpp"
#include "tree_paths.hpp"

namespace tecs::loop {
namespace {

struct CrawlRecord {
  double final_distance_m = 0.0;
  double largest_station_sf_g = 0.0;   //!< on any SBRF axis
  double largest_cm_offset_m = 0.0;    //!< CM from the Station
  double largest_cm_height_m = 0.0;    //!< CM from the Station along the local vertical
  double mean_front_sbrf = 0.0;        //!< elevator, over the cruise [m/s^2]
  double mean_along_track_cmrf = 0.0;  //!< elevator, over the cruise [m/s^2]
  double cruise_distance_rate = 0.0;   //!< d', measured over the cruise [m/s]
  double orbit_rate = 0.0;
};

const CrawlRecord& paper_crawl() {
  static const CrawlRecord record = [] {
    core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/crawl_1km_to_5km.yaml");
    sc.environment.drag = false;
    sc.environment.tether_drag = false;
    sc.environment.thermal = false;
    sc.control.reel_controller = "paper";
    ClosedLoop loop(sc);
    CrawlRecord r;
    double front = 0.0, along = 0.0, samples = 0.0, d_start = -1.0, t_start = 0.0, d_end = 0.0, t_end = 0.0;
    while (!loop.finished()) {
      loop.step();
      const plant::Measurements m = loop.plant().measure();
      const Eigen::Vector3d station = m.bodies[1].specific_force_sbrf_m_per_s2;
      r.largest_station_sf_g = std::max(r.largest_station_sf_g, station.cwiseAbs().maxCoeff() / core::kStandardGravity_m_per_s2);
      r.largest_cm_offset_m = std::max(r.largest_cm_offset_m, m.bodies[1].position_cmrf_m.norm());
      r.largest_cm_height_m = std::max(r.largest_cm_height_m, std::abs(m.bodies[1].position_cmrf_m.z()));
      if (loop.last_guidance() && loop.last_guidance()->phase == core::CrawlPhase::cruising) {
        const Eigen::Vector3d sf_cmrf = m.eci_from_cmrf.transpose() * m.bodies[2].specific_force_eci_m_per_s2;
        front += m.bodies[2].specific_force_sbrf_m_per_s2.x();
        along += sf_cmrf.x();
        samples += 1.0;
        if (d_start < 0.0) {
          d_start = m.segments[1].length_m;
          t_start = loop.plant().time_s();
        }
        d_end = m.segments[1].length_m;
        t_end = loop.plant().time_s();
      }
      r.orbit_rate = loop.last_sensors().orbit_rate_rad_per_s;
    }
    r.final_distance_m = loop.plant().measure().segments[1].length_m;
    r.mean_front_sbrf = front / samples;
    r.mean_along_track_cmrf = along / samples;
    r.cruise_distance_rate = (d_end - d_start) / (t_end - t_start);
    return r;
  }();
  return record;
}

// The stretch correction and the cut-off placed at the target: within 2 m of 5 km after the
// dampers have settled it (4000 s after the cut-off).
TEST(PaperCrawl, EndsWithinTwoMetresOfFiveKilometres) {
  RecordProperty("final_distance_m", std::to_string(paper_crawl().final_distance_m));
  EXPECT_NEAR(paper_crawl().final_distance_m, 5000.0, 2.0);
}

// The Station stays a microgravity laboratory: below 1e-5 g on every axis throughout.
TEST(PaperCrawl, StationStaysBelowTheMicrogravityRequirement) {
  RecordProperty("largest_station_g", std::to_string(paper_crawl().largest_station_sf_g));
  EXPECT_LT(paper_crawl().largest_station_sf_g, 1e-5);
}

// The lower reel keeps the CM at the Station (the m3/m1 feed-forward, the slow hold, and the
// Coriolis offsets made neutral: controllers/centre_of_mass_hold.hpp). Along the local
// vertical, where an offset h adds the gradient 3 Omega^2 h to the Station's longitudinal
// reading, it stays within 0.25 m (9.6e-8 g, a quarter of the 3.6e-7 g DC; measured 0.14 m;
// 0.67 m with the plain Coriolis offsets). Along track it moves up to 8 m: the crawl's
// Coriolis load bends the chain, and a bent chain's CM is off its line; the gradient along
// track is zero, so that costs the Station nothing. The bound there is 12 m (4.6e-6 g were it
// vertical, half the requirement).
TEST(PaperCrawl, CentreOfMassStaysAtTheStation) {
  RecordProperty("largest_cm_offset_m", std::to_string(paper_crawl().largest_cm_offset_m));
  RecordProperty("largest_cm_height_m", std::to_string(paper_crawl().largest_cm_height_m));
  EXPECT_LT(paper_crawl().largest_cm_height_m, 0.25);
  EXPECT_LT(paper_crawl().largest_cm_offset_m, 12.0);
}

// The Coriolis load: climbing at d' the elevator is pushed back by 2 Omega d', and its tether
// pushes it forward as much. In the local-vertical frame (CMRF x) that holds to 2 %: what
// remains is d theta'' and 2 theta' d' (theta' ~ 2e-6 rad/s << Omega). Along SBRF front, the
// paper's axis, it holds within the 10 %: the chain lags by theta ~ -0.015 rad during
// the cruise, so SBRF front also picks up theta times the 1e-2 m/s^2 longitudinal force.
TEST(PaperCrawl, FrontAccelerationIsTheCoriolisLoad) {
  const CrawlRecord& r = paper_crawl();
  const double coriolis = 2.0 * r.orbit_rate * std::abs(r.cruise_distance_rate);
  RecordProperty("front_over_coriolis", std::to_string(r.mean_front_sbrf / coriolis));
  EXPECT_NEAR(r.mean_along_track_cmrf / coriolis, 1.0, 0.02);
  EXPECT_NEAR(std::abs(r.mean_front_sbrf) / coriolis, 1.0, 0.10);
}

}  // namespace
}  // namespace tecs::loop
