// The paper's station-keeping claims ("Numerical Results / Station-Keeping", Figs. 4-5) as
// checks on the shipped scenario, run closed loop in process for its 20 orbits (as `tecs run`;
// the DDS stack reproduces it bit for bit, tests/dds) and analysed by the library of
// `tecs analyze`. About 10 s for the full run, 10 s more for the causes.
//
// "Of the order of X" is read as within a factor sqrt(10) of X either way (the report's own
// reading, analysis/src/report.cpp): the paper reads its orders off log-scale figures. Every
// amplitude claim is asserted, one in the reading the signal allows: the elevator's "harmonic
// components of 1e-7 g for frequencies between 1e-3 and 1e-2 Hz" are thermal shocks damped at
// 90 % of critical, a train of transients whose energy spreads over the orbital harmonics near
// the tethers' longitudinal modes, so they are checked as the band's rms (7.0e-8 g); the band's
// strongest single line, 2.7e-8 g, is below that order, and the report shows both
// (docs/physics.md, "The paper's environment"). The Station's front holds at the shipped
// atmosphere, the solar minimum of the paper's date (2.5e-8 g; 7.1e-8 g with a mid-cycle
// Sun), and without drag whatever the atmosphere.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tecs/analysis/analyze.hpp"
#include "tecs/analysis/paper_values.hpp"
#include "tecs/analysis/spectrum.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/loop/closed_loop_run.hpp"
#include "test_output_dir.hpp"
#include "tree_paths.hpp"

namespace tecs::analysis {
namespace {

const double kOrderFactor = std::sqrt(10.0);

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

core::Scenario shipped_station_keeping() {
  return core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
}

Analysis run_and_analyze(const core::Scenario& sc, const std::string& name) {
  const auto dir = testing::fresh_test_dir("paper_amplitudes_" + name);
  loop::run_closed_loop_to_folder(sc, dir / "out");
  AnalyzeOptions opt;
  opt.run = dir / "out";
  opt.figures = FigureSet::none;
  return analyze(opt);
}

void expect_of_the_order(double ours, double paper_value, const std::string& what) {
  EXPECT_GE(std::abs(ours), paper_value / kOrderFactor) << what << ": " << ours << " g against order " << paper_value;
  EXPECT_LE(std::abs(ours), paper_value * kOrderFactor) << what << ": " << ours << " g against order " << paper_value;
}

TEST(PaperAmplitudes, StationKeepingAsShipped) {
  const core::Scenario sc = shipped_station_keeping();
  const Analysis a = run_and_analyze(sc, "shipped");
  const auto& st = a.station_accelerations.axes;
  const auto& el = a.elevator_accelerations.axes;
  const double f_orbit = a.station_keeping.orbital_frequency_Hz;
  ASSERT_GT(f_orbit, 0.0);
  for (int axis = 0; axis < 3; ++axis) {
    RecordProperty("station_axis" + std::to_string(axis) + "_peak_fluctuation_g", sci(st[axis].peak_fluctuation_g));
    RecordProperty("elevator_axis" + std::to_string(axis) + "_peak_fluctuation_g", sci(el[axis].peak_fluctuation_g));
  }

  // "The amplitudes of the front and side accelerations are of the order of 1e-8 g". The front
  // is the drag's diurnal swing (its line at Omega, 1.8e-8 g) and J2's line at 2 Omega (8e-9 g)
  // on a Station whose lateral mode is damped (controllers/station_lateral_damper.hpp).
  expect_of_the_order(st[0].peak_fluctuation_g, paper::kStationFrontSideOrder_g, "Station front peak |a - DC|");
  expect_of_the_order(st[1].peak_fluctuation_g, paper::kStationFrontSideOrder_g, "Station side peak |a - DC|");

  // Fig. 4d: "a main harmonic at the orbital frequency (f = 1.8e-4 Hz) and a smaller harmonic at
  // twice the orbital frequency": the front's strongest line is the orbital one, within two bins.
  const auto& front = st[0].spectrum;
  const SpectralLine front_main = strongest_line(front, 0.0, front.frequency_Hz.back());
  const SpectralLine front_1 = line_near(front, f_orbit), front_2 = line_near(front, 2.0 * f_orbit);
  RecordProperty("station_front_orbital_line_g", sci(front_1.amplitude));
  RecordProperty("station_front_twice_orbital_line_g", sci(front_2.amplitude));
  EXPECT_NEAR(front_main.frequency_Hz, f_orbit, 2.0 * front.bin_width_Hz) << front_main.amplitude << " g";
  EXPECT_LT(front_2.amplitude, front_1.amplitude);
  // Fig. 4e: "two harmonics at the same frequencies as the previous case but with inverted
  // amplitudes": the side's line at 2 Omega stronger than at Omega.
  const auto& side = st[1].spectrum;
  const SpectralLine side_1 = line_near(side, f_orbit), side_2 = line_near(side, 2.0 * f_orbit);
  RecordProperty("station_side_orbital_line_g", sci(side_1.amplitude));
  RecordProperty("station_side_twice_orbital_line_g", sci(side_2.amplitude));
  EXPECT_GT(side_2.amplitude, side_1.amplitude);

  // Fig. 4f: longitudinal lines "of approximately 3e-3 Hz": one significant figure, 2.5-3.5e-3 Hz.
  ASSERT_TRUE(a.station_keeping.station_long_thermal_line.has_value());
  const double station_thermal_Hz = a.station_keeping.station_long_thermal_line->frequency_Hz;
  RecordProperty("station_long_thermal_line_Hz", sci(station_thermal_Hz));
  EXPECT_NEAR(station_thermal_Hz, paper::kStationThermalLine_Hz, 0.5e-3);

  // Fig. 5: "the orders of magnitude of the fluctuations of the front and side components are
  // 1e-7 and 1e-8 g". The front's 2.8e-7 g is J2's two lines (1.5e-7 g each at Omega and
  // 2 Omega); before the Station's lateral mode was damped its line at 1.79 Omega took it to
  // 3.2e-7, past the order's top (controllers/station_lateral_damper.hpp).
  expect_of_the_order(el[0].peak_fluctuation_g, paper::kElevatorFrontOrder_g, "elevator front peak |a - DC|");
  // Fig. 5: the elevator's side fluctuation "of the order of 1e-8 g".
  expect_of_the_order(el[1].peak_fluctuation_g, paper::kElevatorSideOrder_g, "elevator side peak |a - DC|");
  // Fig. 5f: "the harmonic at the orbital frequency, with an amplitude of the order of 1e-6 g".
  const double orbital_line_g = a.station_keeping.elevator_long_orbital_line.amplitude;
  RecordProperty("elevator_long_orbital_line_g", sci(orbital_line_g));
  expect_of_the_order(orbital_line_g, paper::kElevatorOrbitalLine_g, "elevator longitudinal orbital line");
  // Conclusions: "harmonic components ... of 1e-7 g for frequencies between 1e-3 and 1e-2 Hz":
  // the band's rms (the header says why not its strongest line, reported beside it).
  ASSERT_TRUE(a.station_keeping.elevator_long_thermal_band_rms_g.has_value());
  ASSERT_TRUE(a.station_keeping.elevator_long_thermal_line.has_value());
  RecordProperty("elevator_long_thermal_band_rms_g", sci(*a.station_keeping.elevator_long_thermal_band_rms_g));
  RecordProperty("elevator_long_thermal_line_g", sci(a.station_keeping.elevator_long_thermal_line->amplitude));
  expect_of_the_order(*a.station_keeping.elevator_long_thermal_band_rms_g, paper::kElevatorThermalLines_g,
                      "elevator longitudinal rms in 1e-3..1e-2 Hz");
  // "The front and side components show harmonics at the orbital frequency and at twice the
  // orbital frequency": each a local maximum of its spectrum (higher than both neighbours of
  // its peak bin), the front's and the side's.
  for (int axis : {0, 1}) {
    const auto& s = el[axis].spectrum;
    for (double f : {f_orbit, 2.0 * f_orbit}) {
      const SpectralLine l = line_near(s, f);
      ASSERT_GT(l.index, 0u);
      ASSERT_LT(l.index + 1, s.amplitude.size());
      EXPECT_GT(s.amplitude[l.index], s.amplitude[l.index - 1]) << "elevator axis " << axis << " at " << f << " Hz";
      EXPECT_GT(s.amplitude[l.index], s.amplitude[l.index + 1]) << "elevator axis " << axis << " at " << f << " Hz";
    }
  }
}

// What the paper says causes them. Six orbits each (the orbital line on bin 6, 2 Omega on 12).
// A model "causes" a line here when turning it off lowers the line by more than 10 % (measured
// 28 % without J2 and 94 % without drag for the Station's front over six orbits); "accounts for the dc" when, off, the DC falls below
// 5 % of its value (measured 1.3 % for the elevator's front at the shipped solar minimum: J2,
// the tethers and the heat leave 2.9e-10 g of DC beside the drag's 2.2e-8 g).
TEST(PaperAmplitudes, WhatCausesTheLines) {
  core::Scenario sc = shipped_station_keeping();
  sc.simulation.duration_s = 6.0 * paper::kOrbitalPeriod_s - std::fmod(6.0 * paper::kOrbitalPeriod_s, sc.simulation.output_interval_s);
  const Analysis on = run_and_analyze(sc, "all_models");
  core::Scenario no_j2 = sc, no_drag = sc;
  no_j2.environment.j2 = false;
  no_drag.environment.drag = false;
  const Analysis without_j2 = run_and_analyze(no_j2, "no_j2");
  const Analysis without_drag = run_and_analyze(no_drag, "no_drag");
  const double f_orbit = on.station_keeping.orbital_frequency_Hz;
  auto front_line = [&](const Analysis& a) { return line_near(a.station_accelerations.axes[0].spectrum, f_orbit).amplitude; };

  // Fig. 4d: the front's orbital harmonic is "caused by the J2 gravity term and the drag".
  RecordProperty("front_line_g", sci(front_line(on)));
  RecordProperty("front_line_without_j2_g", sci(front_line(without_j2)));
  RecordProperty("front_line_without_drag_g", sci(front_line(without_drag)));
  EXPECT_LT(front_line(without_j2), 0.9 * front_line(on));
  EXPECT_LT(front_line(without_drag), 0.9 * front_line(on));
  // "The drag also accounts for the dc component of the front acceleration" (the elevator's).
  const double front_dc = on.elevator_accelerations.axes[0].spectrum.dc;
  EXPECT_LT(front_dc, 0.0) << "drag opposes the velocity, our front axis";
  EXPECT_LT(std::abs(without_drag.elevator_accelerations.axes[0].spectrum.dc), 0.05 * std::abs(front_dc));
  // "The amplitudes of the front and side accelerations are of the order of 1e-8 g. The
  // amplitudes are influenced by the librations and their coupling with the lateral
  // oscillations": without drag, what J2, the tethers and the heat leave on the Station's front
  // is of that order (measured 8e-9 g over 20 orbits, with its lateral mode damped; 5.5e-8 g
  // undamped). With the drag it is the drag's level that sets it (docs/physics.md).
  const double front_without_drag = without_drag.station_accelerations.axes[0].peak_fluctuation_g;
  RecordProperty("station_front_peak_without_drag_g", sci(front_without_drag));
  expect_of_the_order(front_without_drag, paper::kStationFrontSideOrder_g, "Station front peak |a - DC| without drag");
  // Fig. 5f: the elevator's longitudinal orbital line "is caused by the J2 gravity term".
  const double orbital = on.station_keeping.elevator_long_orbital_line.amplitude;
  EXPECT_LT(without_j2.station_keeping.elevator_long_orbital_line.amplitude, 0.1 * orbital);
}

}  // namespace
}  // namespace tecs::analysis
