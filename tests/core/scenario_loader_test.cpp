// Tests of the scenario loader (core/src/scenario_loader.cpp) and of the YAML reader under it.
// Each refusal is checked for its place (file, line, key path) and for the words that tell the
// user what is accepted; each accepted file for the values it must give, in SI.

#include "tecs/core/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>

#include "tecs/core/constants.hpp"
#include "tree_paths.hpp"

namespace tecs::core {
namespace {

// A small valid scenario: the paper's four bodies. Tests change one line of it at a time.
const std::string kBase = R"(name: test
bodies:
  - name: lower_platform
    mass_kg: 10000
    frontal_area_m2: 10
  - name: station
    mass_kg: 306000
    frontal_area_m2: 2700
  - name: elevator
    mass_kg: 5000
    frontal_area_m2: 10
    crawler: {max_speed_m_s: 2, max_acceleration_m_s2: 0.01}
  - name: upper_platform
    mass_kg: 10000
    frontal_area_m2: 10
segments:
  - name: lower_tether
    between: [lower_platform, station]
    natural_length_m: 10500
    reel: {at: station, max_rate_m_s: 1, max_acceleration_m_s2: 0.1}
  - name: upper_inner
    between: [station, elevator]
    natural_length_m: 1000
  - name: upper_outer
    between: [elevator, upper_platform]
    natural_length_m: 9000
    reel: {at: upper_platform}
orbit:
  altitude_km: 450
  inclination_deg: 28.5
simulation:
  duration_s: 100
  output_interval_s: 1
  control_rate_Hz: 10
  integrator: {method: rk4, step_s: 0.1}
maneuver:
  start_s: 10
  target_distance_m: 5000
)";

// `text` with its only occurrence of `from` replaced by `to`.
std::string with(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "test text has twice: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, std::string_view needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "test text lacks: " << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

ScenarioError error_of(const std::string& text) {
  try {
    parse_scenario(text, "test.yaml");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "the scenario was accepted";
  return ScenarioError("", 0, 0, "", "accepted");
}

// The text is refused at test.yaml:`line`, key `key`, with `words` in the message; what()
// starts "test.yaml:LINE:COL: KEY: ".
void expect_refused(const std::string& text, int line, const std::string& key, const std::string& words) {
  const ScenarioError e = error_of(text);
  const std::string what = e.what();
  EXPECT_EQ(e.file(), "test.yaml") << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_GE(e.column(), 1) << what;
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_NE(e.message().find(words), std::string::npos) << "message lacks '" << words << "': " << what;
  const std::string head = "test.yaml:" + std::to_string(line) + ":" + std::to_string(e.column()) + ": " + (key.empty() ? "" : key + ": ");
  EXPECT_EQ(what.rfind(head, 0), 0u) << "what() should start '" << head << "': " << what;
}

// kBase with `from` replaced by `to` is refused on the line of `at` (default: of `to`).
void expect_line_refused(std::string_view from, std::string_view to, const std::string& key, const std::string& words,
                         std::string_view at = {}) {
  const std::string text = with(kBase, from, to);
  expect_refused(text, line_of(text, at.empty() ? to : at), key, words);
}

TEST(ScenarioLoader, BaseScenarioIsAccepted) {
  const Scenario s = parse_scenario(kBase, "test.yaml");
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.source_file, "test.yaml");
  ASSERT_EQ(s.bodies.size(), 4u);
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.crawler_index(), std::optional<std::size_t>(2));
  EXPECT_EQ(s.body_index("upper_platform"), std::optional<std::size_t>(3));
  EXPECT_EQ(s.body_index("nobody"), std::nullopt);
}

// ---- the form of the messages ---------------------------------------------------------------

TEST(ScenarioLoader, MessageNamesFileLineColumnKeyUnitAndRange) {
  const std::string text = with(kBase, "mass_kg: 306000", "mass_kg: -5");
  const ScenarioError e = error_of(text);
  EXPECT_EQ(std::string(e.what()),
            "test.yaml:" + std::to_string(line_of(text, "mass_kg: -5")) + ":14: bodies[1].mass_kg: must be > 0 kg, got -5");
  EXPECT_EQ(e.column(), 14);
}

TEST(ScenarioLoader, SyntaxErrorIsAScenarioErrorWithLine) {
  const std::string text = with(kBase, "between: [station, elevator]", "between: [station, elevator");
  const ScenarioError e = error_of(text);
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_GE(e.line(), line_of(text, "between: [station, elevator"));
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("test.yaml:" + std::to_string(e.line()) + ":", 0), 0u) << e.what();
}

TEST(ScenarioLoader, FileThatCannotBeOpenedNamesPathAndReason) {
  const std::string path = tecs::testing::source_dir().string() + "/scenarios/no_such_file.yaml";
  try {
    load_scenario(path);
    FAIL() << "a missing file was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the scenario file: No such file or directory");
  }
}

TEST(ScenarioLoader, EmptyFileIsRefused) {
  const ScenarioError e = error_of("# nothing but a comment\n");
  EXPECT_NE(std::string(e.what()).find("test.yaml: holds no YAML document"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, SeveralDocumentsAreRefused) {
  expect_refused(kBase + "---\nname: second\n", line_of(kBase + "---\nname: second\n", "name: second"), "", "2 YAML documents");
}

// ---- unknown, missing and duplicate keys ----------------------------------------------------

TEST(ScenarioLoader, UnknownTopLevelKeySuggestsTheClosest) {
  expect_line_refused("orbit:\n", "enviroment: {j2: true}\norbit:\n", "enviroment", "unknown key; did you mean 'environment'?");
}

TEST(ScenarioLoader, UnknownNestedKeySuggestsTheClosest) {
  expect_line_refused("    mass_kg: 306000\n", "    mass_kg: 306000\n    mass: 5\n", "bodies[1].mass",
                      "unknown key; did you mean 'mass_kg'?", "mass: 5");
  expect_line_refused("integrator: {method: rk4, step_s: 0.1}", "integrator: {method: rk4, step_s: 0.1, stepsize: 1}",
                      "simulation.integrator.stepsize", "unknown key");
  expect_line_refused("reel: {at: upper_platform}", "reel: {at: upper_platform, max_rate: 1}", "segments[2].reel.max_rate",
                      "did you mean 'max_rate_m_s'?");
}

TEST(ScenarioLoader, UnknownKeyListsTheAcceptedOnes) {
  const ScenarioError e = error_of(with(kBase, "  altitude_km: 450\n", "  altitude_km: 450\n  period_s: 5615\n"));
  EXPECT_EQ(e.key(), "orbit.period_s");
  EXPECT_NE(e.message().find("accepted here: altitude_km, inclination_deg, raan_deg"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, MissingRequiredValueIsNamedAtItsMap) {
  const std::string no_mass = with(kBase, "    mass_kg: 306000\n", "");
  expect_refused(no_mass, line_of(no_mass, "  - name: station"), "bodies[1].mass_kg", "missing required key; expected a number > 0 kg");
  const std::string no_altitude = with(kBase, "  altitude_km: 450\n", "");
  expect_refused(no_altitude, line_of(no_altitude, "inclination_deg"), "orbit.altitude_km",
                 "missing required key; expected a number >= 100 km");
  expect_refused(with(kBase, "name: test\n", "description: no name\n"), 1, "name", "missing required key");
  const std::string no_duration = with(kBase, "  duration_s: 100\n", "");
  expect_refused(no_duration, line_of(no_duration, "output_interval_s"), "simulation.duration_s", "missing required key");
  const std::string no_between = with(kBase, "    between: [station, elevator]\n", "");
  expect_refused(no_between, line_of(no_between, "  - name: upper_inner"), "segments[1].between", "missing required key");
}

TEST(ScenarioLoader, MissingKeyPointsAtAMisspellingOfIt) {
  const std::string text = with(kBase, "mass_kg: 306000", "mass_kh: 306000");
  const ScenarioError e = error_of(text);
  EXPECT_EQ(e.key(), "bodies[1].mass_kg");
  EXPECT_NE(e.message().find("is 'mass_kh' on line " + std::to_string(line_of(text, "mass_kh")) + " a misspelling"), std::string::npos)
      << e.what();
}

TEST(ScenarioLoader, DuplicateKeyIsRefused) {
  expect_line_refused("  inclination_deg: 28.5\n", "  inclination_deg: 28.5\n  altitude_km: 500\n", "orbit.altitude_km",
                      "duplicate key (first given at line " + std::to_string(line_of(kBase, "altitude_km")) + ")", "altitude_km: 500");
}

// ---- wrong types and non-finite numbers -----------------------------------------------------

TEST(ScenarioLoader, WrongTypeIsRefused) {
  expect_line_refused("mass_kg: 306000", "mass_kg: \"306000\"", "bodies[1].mass_kg", "must be a number > 0 kg, got the string \"306000\"");
  expect_line_refused("mass_kg: 306000", "mass_kg: {value: 306000}", "bodies[1].mass_kg", "must be a number > 0 kg, got a map");
  expect_line_refused("mass_kg: 306000", "mass_kg: [306000]", "bodies[1].mass_kg", "got a list");
  expect_line_refused("altitude_km: 450", "altitude_km: high", "orbit.altitude_km", "must be a number >= 100 km, got high");
  expect_line_refused("name: station", "name: [station]", "bodies[1].name", "must be a text value, got a list");
  expect_line_refused("control_rate_Hz: 10", "control_rate_Hz:", "simulation.control_rate_Hz", "got no value");
  expect_line_refused("orbit:\n", "environment: {j2: yes}\norbit:\n", "environment.j2", "must be true or false, got yes");
}

TEST(ScenarioLoader, WrongTypeOfASectionIsRefused) {
  expect_line_refused("  altitude_km: 450\n  inclination_deg: 28.5\n", " [450, 28.5]\n", "orbit", "must be a map of keys, got a list");
  const std::string text = with(kBase, "bodies:\n", "bodies: {station: 1}\nunused:\n");
  expect_refused(text, 2, "bodies", "must be a list, got a map");
}

TEST(ScenarioLoader, NaNIsRefused) {
  expect_line_refused("mass_kg: 5000", "mass_kg: .nan", "bodies[2].mass_kg", "(finite), got .nan");
  expect_line_refused("mass_kg: 5000", "mass_kg: nan", "bodies[2].mass_kg", "(finite), got nan");
  expect_line_refused("mass_kg: 5000", "mass_kg: .NaN", "bodies[2].mass_kg", "(finite)");
}

TEST(ScenarioLoader, InfinityIsRefused) {
  expect_line_refused("altitude_km: 450", "altitude_km: .inf", "orbit.altitude_km", "(finite), got .inf");
  expect_line_refused("altitude_km: 450", "altitude_km: inf", "orbit.altitude_km", "(finite), got inf");
  expect_line_refused("duration_s: 100", "duration_s: -.inf", "simulation.duration_s", "(finite), got -.inf");
  expect_line_refused("duration_s: 100", "duration_s: 1e999", "simulation.duration_s", "(finite), got 1e999");
}

// ---- ranges ---------------------------------------------------------------------------------

TEST(ScenarioLoader, MassMustBePositive) {
  expect_line_refused("mass_kg: 306000", "mass_kg: 0", "bodies[1].mass_kg", "must be > 0 kg, got 0");
  expect_line_refused("mass_kg: 5000", "mass_kg: -5", "bodies[2].mass_kg", "must be > 0 kg, got -5");
  expect_line_refused("frontal_area_m2: 2700", "frontal_area_m2: -1", "bodies[1].frontal_area_m2", "must be >= 0 m^2, got -1");
}

TEST(ScenarioLoader, LengthMustBePositive) {
  expect_line_refused("natural_length_m: 1000", "natural_length_m: 0", "segments[1].natural_length_m", "must be > 0 m, got 0");
  expect_line_refused("natural_length_m: 9000", "stretched_length_m: -9000", "segments[2].stretched_length_m", "must be > 0 m, got -9000");
}

TEST(ScenarioLoader, DiameterMustBePositive) {
  const std::string text = with(kBase, "bodies:\n", "materials:\n  kevlar:\n    diameter_m: 0\nbodies:\n");
  expect_refused(text, line_of(text, "diameter_m"), "materials.kevlar.diameter_m", "must be > 0 m, got 0");
  const std::string other = with(kBase, "bodies:\n", "materials:\n  thin: {diameter_m: -1e-3}\nbodies:\n");
  expect_refused(other, line_of(other, "thin"), "materials.thin.diameter_m", "must be > 0 m, got -1e-3");
}

TEST(ScenarioLoader, InclinationMustBeWithin0And180Degrees) {
  expect_line_refused("inclination_deg: 28.5", "inclination_deg: 181", "orbit.inclination_deg", "must be in [0, 180] deg, got 181");
  expect_line_refused("inclination_deg: 28.5", "inclination_deg: -0.5", "orbit.inclination_deg", "must be in [0, 180] deg, got -0.5");
  EXPECT_NO_THROW(parse_scenario(with(kBase, "inclination_deg: 28.5", "inclination_deg: 180"), "test.yaml"));
}

TEST(ScenarioLoader, AltitudeMustBeAtLeast100Km) {
  expect_line_refused("altitude_km: 450", "altitude_km: 99.9", "orbit.altitude_km", "must be >= 100 km, got 99.9");
  EXPECT_NO_THROW(parse_scenario(with(kBase, "altitude_km: 450", "altitude_km: 100"), "test.yaml"));
}

TEST(ScenarioLoader, OtherRangesAreChecked) {
  expect_line_refused("  altitude_km: 450\n", "  altitude_km: 450\n  sun_ecliptic_longitude_deg: 360\n", "orbit.sun_ecliptic_longitude_deg",
                      "must be in [0, 360) deg, got 360", "sun_ecliptic");
  expect_line_refused("orbit:\n", "initial: {libration_in_plane_deg: 91}\norbit:\n", "initial.libration_in_plane_deg",
                      "must be in [-90, 90] deg, got 91");
  expect_line_refused("orbit:\n", "initial: {tether_temperature_K: 0}\norbit:\n", "initial.tether_temperature_K", "must be > 0 K, got 0");
  expect_line_refused("orbit:\n", "control: {damping_ratio: 0}\norbit:\n", "control.damping_ratio", "must be in (0, 2], got 0");
  expect_line_refused("  start_s: 10\n", "  start_s: 10\n  gamma: 0.5\n", "maneuver.gamma", "must be >= 1, got 0.5", "gamma");
  expect_line_refused("  start_s: 10\n", "  start_s: -1\n", "maneuver.start_s", "must be >= 0 s, got -1");
  expect_line_refused("  start_s: 10\n", "  start_s: 100\n", "maneuver.start_s", "must be < simulation.duration_s (100 s)");
}

// ---- the chain ------------------------------------------------------------------------------

TEST(ScenarioLoader, SegmentMustJoinConsecutiveBodies) {
  expect_line_refused("between: [station, elevator]", "between: [station, upper_platform]", "segments[1].between",
                      "must be [station, elevator]: segments[1] joins bodies[1] and bodies[2]");
  expect_line_refused("between: [station, elevator]", "between: [elevator, station]", "segments[1].between", "got [elevator, station]");
  expect_line_refused("between: [station, elevator]", "between: [station]", "segments[1].between",
                      "must be a list of 2 body names [lower, upper], got a list of 1");
}

TEST(ScenarioLoader, AtLeastTwoBodies) {
  const std::string text = "name: one\nbodies:\n  - {name: station, mass_kg: 306000}\nsegments: []\n";
  expect_refused(text, 3, "bodies", "must list at least 2 bodies (lowest first), got 1");
}

TEST(ScenarioLoader, OneSegmentBetweenEachPairOfBodies) {
  const std::string last_segment =
      "  - name: upper_outer\n    between: [elevator, upper_platform]\n    natural_length_m: 9000\n"
      "    reel: {at: upper_platform}\n";
  const std::string text = with(kBase, last_segment, "");
  expect_refused(text, line_of(text, "  - name: lower_tether"), "segments",
                 "must list exactly 3 segments, one between each pair of consecutive bodies (4 bodies), got 2");
}

TEST(ScenarioLoader, NamesMustBeUnique) {
  const std::string text = with(kBase, "name: upper_platform", "name: lower_platform");
  expect_refused(text, line_of(kBase, "name: upper_platform"), "bodies[3].name", "duplicate body name 'lower_platform' (also bodies[0])");
}

TEST(ScenarioLoader, ExactlyOneOfNaturalAndStretchedLength) {
  expect_line_refused("    natural_length_m: 1000\n", "    natural_length_m: 1000\n    stretched_length_m: 1006\n",
                      "segments[1].stretched_length_m", "give exactly one of natural_length_m and stretched_length_m, not both",
                      "stretched_length_m: 1006");
  const std::string neither = with(kBase, "    natural_length_m: 1000\n", "");
  expect_refused(neither, line_of(neither, "  - name: upper_inner"), "segments[1]",
                 "needs exactly one of natural_length_m and stretched_length_m (> 0 m), got neither");
}

TEST(ScenarioLoader, UnknownBodyNamesAreRefused) {
  expect_line_refused("reel: {at: station,", "reel: {at: statoin,", "segments[0].reel.at",
                      "unknown body 'statoin'; did you mean 'station'? (bodies: lower_platform, station, elevator, "
                      "upper_platform)");
  expect_line_refused("orbit:\n", "initial:\n  velocity_offsets_m_s:\n    elevatr: [0, 0.1, 0]\norbit:\n",
                      "initial.velocity_offsets_m_s.elevatr", "unknown body 'elevatr'; did you mean 'elevator'?", "elevatr:");
  expect_line_refused("between: [station, elevator]", "between: [station, lift]", "segments[1].between[1]", "unknown body 'lift'");
}

TEST(ScenarioLoader, ReelMustBeAtAnEndOfItsSegment) {
  expect_line_refused("reel: {at: upper_platform}", "reel: {at: station}", "segments[2].reel.at",
                      "must be an end of this segment: 'elevator' or 'upper_platform', got 'station'");
}

TEST(ScenarioLoader, UnknownMaterialIsRefused) {
  expect_line_refused("    natural_length_m: 1000\n", "    natural_length_m: 1000\n    material: kevlr\n", "segments[1].material",
                      "unknown material 'kevlr'; did you mean 'kevlar'? (materials: kevlar)", "material: kevlr");
}

TEST(ScenarioLoader, VelocityOffsetMustBeThreeNumbers) {
  expect_line_refused("orbit:\n", "initial:\n  velocity_offsets_m_s: {elevator: [0, 0.1]}\norbit:\n",
                      "initial.velocity_offsets_m_s.elevator", "must be a list of 3 numbers [x, y, z] in m/s, got a list of 2",
                      "velocity_offsets_m_s");
}

// ---- rates ----------------------------------------------------------------------------------

TEST(ScenarioLoader, IntegratorStepMustDivideTheControlPeriod) {
  expect_line_refused("step_s: 0.1}", "step_s: 0.03}", "simulation.integrator.step_s",
                      "must divide the control period (0.1 s at 10 Hz) into a whole number of steps (within 1 ns), got 0.03 s");
  expect_line_refused("step_s: 0.1}", "step_s: 0.2}", "simulation.integrator.step_s", "got 0.2 s");
  EXPECT_NO_THROW(parse_scenario(with(kBase, "step_s: 0.1}", "step_s: 0.025}"), "test.yaml"));
}

TEST(ScenarioLoader, DefaultIntegratorStepIsCheckedToo) {
  // 16 Hz: a 62.5 ms tick, shorter than the default 0.1 s step.
  const std::string text =
      with(with(kBase, "  integrator: {method: rk4, step_s: 0.1}\n", ""), "control_rate_Hz: 10", "control_rate_Hz: 16");
  const ScenarioError e = error_of(text);
  EXPECT_EQ(e.key(), "simulation.integrator.step_s") << e.what();
  EXPECT_EQ(e.line(), line_of(text, "duration_s")) << e.what();
  EXPECT_NE(e.message().find("got 0.1 s (default)"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, ControlRateMustBeWithin1And1000Hz) {
  expect_line_refused("control_rate_Hz: 10", "control_rate_Hz: 0.5", "simulation.control_rate_Hz", "must be in [1, 1000] Hz, got 0.5");
  expect_line_refused("control_rate_Hz: 10", "control_rate_Hz: 2000", "simulation.control_rate_Hz", "must be in [1, 1000] Hz, got 2000");
}

TEST(ScenarioLoader, ControlPeriodMustBeAWholeNumberOfNanoseconds) {
  expect_line_refused("control_rate_Hz: 10", "control_rate_Hz: 3", "simulation.control_rate_Hz",
                      "must give a control period 1e9/rate of a whole number of nanoseconds, got 3 Hz (333333333.333 ns)");
}

TEST(ScenarioLoader, OutputIntervalMustBeAWholeMultipleOfTheControlPeriod) {
  expect_line_refused("output_interval_s: 1", "output_interval_s: 0.15", "simulation.output_interval_s",
                      "must be a whole multiple of the control period (0.1 s at 10 Hz), got 0.15 s");
  expect_line_refused("output_interval_s: 1", "output_interval_s: 0.05", "simulation.output_interval_s", "got 0.05 s");
}

TEST(ScenarioLoader, DurationMustBeAWholeMultipleOfTheControlPeriod) {
  expect_line_refused("duration_s: 100", "duration_s: 100.05", "simulation.duration_s",
                      "must be a whole multiple of the control period (0.1 s at 10 Hz), got 100.05 s");
}

// ---- maneuver and crawler -------------------------------------------------------------------

TEST(ScenarioLoader, ManeuverTakesExactlyOneTarget) {
  expect_line_refused("  target_distance_m: 5000\n", "  target_distance_m: 5000\n  target_g_level: 1e-3\n", "maneuver.target_g_level",
                      "give exactly one of target_distance_m and target_g_level, not both", "target_g_level");
  const std::string neither = with(kBase, "  target_distance_m: 5000\n", "");
  expect_refused(neither, line_of(neither, "start_s: 10"), "maneuver",
                 "needs exactly one of target_distance_m (> 0 m) and target_g_level (> 0 g), got neither");
}

TEST(ScenarioLoader, ChiMustBeStrictlyBetween0And1) {
  for (const char* chi : {"0", "1", "1.5", "-0.2"}) {
    expect_line_refused("  start_s: 10\n", std::string("  start_s: 10\n  chi: ") + chi + "\n", "maneuver.chi",
                        std::string("must be in (0, 1), got ") + chi, "chi:");
  }
}

TEST(ScenarioLoader, AlphaMustBePositive) {
  expect_line_refused("  start_s: 10\n", "  start_s: 10\n  alpha_per_s: 0\n", "maneuver.alpha_per_s", "must be > 0 1/s, got 0",
                      "alpha_per_s");
  expect_line_refused("  start_s: 10\n", "  start_s: 10\n  alpha_per_s: -1e-3\n", "maneuver.alpha_per_s", "must be > 0 1/s, got -1e-3",
                      "alpha_per_s");
}

TEST(ScenarioLoader, AtMostOneCrawler) {
  expect_line_refused("    frontal_area_m2: 2700\n", "    frontal_area_m2: 2700\n    crawler: {max_speed_m_s: 1}\n", "bodies[2].crawler",
                      "at most one body can have a crawler; 'station' (bodies[1]) has one already", "crawler: {max_speed_m_s: 2");
}

TEST(ScenarioLoader, CrawlerMustBeOnAnInnerBody) {
  const std::string moved = with(with(kBase, "    crawler: {max_speed_m_s: 2, max_acceleration_m_s2: 0.01}\n", ""),
                                 "    mass_kg: 10000\n    frontal_area_m2: 10\n  - name: station",
                                 "    mass_kg: 10000\n    crawler: {}\n    frontal_area_m2: 10\n  - name: station");
  expect_refused(moved, line_of(moved, "crawler: {}"), "bodies[0].crawler",
                 "only an inner body can crawl (it moves along the tether on both sides of it); 'lower_platform' is an "
                 "end of the chain");
}

TEST(ScenarioLoader, ManeuverNeedsACrawler) {
  const std::string text = with(kBase, "    crawler: {max_speed_m_s: 2, max_acceleration_m_s2: 0.01}\n", "");
  expect_refused(text, line_of(text, "start_s: 10"), "maneuver", "needs a body with a crawler");
}

// ---- orbit epoch ----------------------------------------------------------------------------

TEST(ScenarioLoader, EpochMustBeIso8601Utc) {
  const std::string at = "  altitude_km: 450\n";
  for (const char* bad : {"2017-01-01 00:00:00", "2017-1-01T00:00:00Z", "2017-02-29T00:00:00Z", "2017-01-01T24:00:00Z"}) {
    expect_line_refused(at, at + "  epoch_utc: \"" + bad + "\"\n", "orbit.epoch_utc",
                        "must be a UTC time \"YYYY-MM-DDThh:mm:ssZ\" (ISO 8601), got '" + std::string(bad) + "'", "epoch_utc");
  }
  const Scenario s = parse_scenario(with(kBase, at, at + "  epoch_utc: 2016-02-29T23:59:59Z\n"), "test.yaml");
  EXPECT_EQ(s.orbit.epoch_utc, std::optional<std::string>("2016-02-29T23:59:59Z"));
}

TEST(ScenarioLoader, EpochAndSunLongitudeAreExclusive) {
  expect_line_refused("  altitude_km: 450\n", "  altitude_km: 450\n  epoch_utc: 2017-01-01T00:00:00Z\n  sun_ecliptic_longitude_deg: 90\n",
                      "orbit.sun_ecliptic_longitude_deg", "give at most one of epoch_utc and sun_ecliptic_longitude_deg", "sun_ecliptic");
}

TEST(ScenarioLoader, UnknownChoiceListsTheAcceptedNames) {
  expect_line_refused("method: rk4", "method: rk5", "simulation.integrator.method",
                      "must be one of rk4, dopri45, abm4, leapfrog, got 'rk5'; did you mean 'rk4'?");
  expect_line_refused("orbit:\n", "initial: {tethers: slack}\norbit:\n", "initial.tethers",
                      "must be one of equilibrium, natural, got 'slack'");
}

// ---- the environment section -----------------------------------------------------------------

// Every environment key refuses a value out of its range at its own line, with its unit.
TEST(ScenarioLoader, EnvironmentRangesAreChecked) {
  const std::string at = "orbit:\n";
  const auto refused = [&](const std::string& entry, const std::string& key, const std::string& words) {
    expect_line_refused(at, "environment:\n  " + entry + "\n" + at, "environment." + key, words, entry);
  };
  refused("f107_sfu: 49", "f107_sfu", "must be in [50, 400] sfu, got 49");
  refused("f107_81day_mean_sfu: 401", "f107_81day_mean_sfu", "must be in [50, 400] sfu, got 401");
  refused("kp: 9.5", "kp", "must be in [0, 9], got 9.5");
  refused("kp: -1", "kp", "must be in [0, 9], got -1");
  refused("tether_drag_coefficient: -0.1", "tether_drag_coefficient", "must be >= 0, got -0.1");
  refused("solar_flux_W_m2: 2500", "solar_flux_W_m2", "must be in [0, 2000] W/m^2, got 2500");
  refused("earth_albedo: 1.2", "earth_albedo", "must be in [0, 1], got 1.2");
  refused("earth_ir_temperature_K: -3", "earth_ir_temperature_K", "must be in [0, 400] K, got -3");
  refused("kp: \"3\"", "kp", "number");
  refused("shadow_model: conic", "shadow_model", "must be one of cylindrical, conical, got 'conic'; did you mean 'conical'?");
  refused("density_update: step", "density_update", "must be one of tick, evaluation, got 'step'");
  refused("f107: 150", "f107", "unknown key; did you mean 'f107_sfu'?");
}

//! Every parameter of the two environments is equal.
void expect_same_environment(const Environment& got, const Environment& want) {
  EXPECT_EQ(got.j2, want.j2);
  EXPECT_EQ(got.drag, want.drag);
  EXPECT_EQ(got.tether_drag, want.tether_drag);
  EXPECT_EQ(got.thermal, want.thermal);
  EXPECT_EQ(got.shadow_model, want.shadow_model);
  EXPECT_EQ(got.density_update, want.density_update);
  EXPECT_EQ(got.f107_sfu, want.f107_sfu);
  EXPECT_EQ(got.f107_mean_sfu, want.f107_mean_sfu);
  EXPECT_EQ(got.kp, want.kp);
  EXPECT_EQ(got.tether_drag_coefficient, want.tether_drag_coefficient);
  EXPECT_EQ(got.solar_flux_W_per_m2, want.solar_flux_W_per_m2);
  EXPECT_EQ(got.earth_albedo, want.earth_albedo);
  EXPECT_EQ(got.earth_infrared_temperature_K, want.earth_infrared_temperature_K);
}

// The environment keys as written, and the documented defaults when left out.
TEST(ScenarioLoader, EnvironmentKeysAndDefaults) {
  Environment documented;
  documented.shadow_model = Environment::ShadowModel::conical;
  documented.density_update = Environment::DensityUpdate::tick;
  documented.f107_sfu = documented.f107_mean_sfu = 150.0;
  documented.kp = 3.0;
  documented.tether_drag_coefficient = 2.2;
  documented.solar_flux_W_per_m2 = 1361.0;
  documented.earth_albedo = 0.3;
  documented.earth_infrared_temperature_K = 255.0;
  expect_same_environment(parse_scenario(kBase, "test.yaml").environment, documented);

  const std::string section =
      "environment:\n  drag: true\n  tether_drag: true\n  thermal: true\n  shadow_model: cylindrical\n  density_update: evaluation\n"
      "  f107_sfu: 80\n  f107_81day_mean_sfu: 90\n  kp: 5.3\n  tether_drag_coefficient: 2.6\n"
      "  solar_flux_W_m2: 1367\n  earth_albedo: 0.35\n  earth_ir_temperature_K: 250\norbit:\n";
  Environment written = documented;
  written.drag = written.tether_drag = written.thermal = true;
  written.shadow_model = Environment::ShadowModel::cylindrical;
  written.density_update = Environment::DensityUpdate::evaluation;
  written.f107_sfu = 80.0;
  written.f107_mean_sfu = 90.0;
  written.kp = 5.3;
  written.tether_drag_coefficient = 2.6;
  written.solar_flux_W_per_m2 = 1367.0;
  written.earth_albedo = 0.35;
  written.earth_infrared_temperature_K = 250.0;
  expect_same_environment(parse_scenario(with(kBase, "orbit:\n", section), "test.yaml").environment, written);
}

// ---- accepted values: defaults and units ----------------------------------------------------

TEST(ScenarioLoader, Table1DefaultsApplyWhenMaterialKeysAreOmitted) {
  const std::string materials = "materials:\n  kevlar: {diameter_m: 3.0e-3}\n  spectra: {youngs_modulus_Pa: 1.1e11}\nbodies:\n";
  const std::string text =
      with(with(kBase, "bodies:\n", materials), "    natural_length_m: 9000\n", "    natural_length_m: 9000\n    material: spectra\n");
  const Scenario s = parse_scenario(text, "test.yaml");
  const TetherMaterial table1;
  const TetherMaterial& kevlar = s.segments[0].material;
  EXPECT_EQ(kevlar.diameter_m, 3.0e-3);
  EXPECT_EQ(kevlar.youngs_modulus_Pa, 1.96e10);
  EXPECT_EQ(kevlar.linear_density_kg_per_m, 4.85e-3);
  EXPECT_EQ(kevlar.thermal_expansion_per_K, -2.0e-6);
  EXPECT_EQ(kevlar.solar_absorptivity, 0.75);
  EXPECT_EQ(kevlar.emissivity, 0.5);
  EXPECT_EQ(kevlar.specific_heat_J_per_kgK, 2500.0);
  const TetherMaterial& spectra = s.segments[2].material;
  EXPECT_EQ(spectra.youngs_modulus_Pa, 1.1e11);
  EXPECT_EQ(spectra.diameter_m, table1.diameter_m);
  EXPECT_EQ(spectra.linear_density_kg_per_m, table1.linear_density_kg_per_m);
  EXPECT_EQ(spectra.infrared_absorptivity, table1.infrared_absorptivity);
  EXPECT_EQ(spectra.reference_temperature_K, table1.reference_temperature_K);
}

TEST(ScenarioLoader, KevlarExistsWithoutAMaterialsSection) {
  const Scenario s = parse_scenario(kBase, "test.yaml");
  const TetherMaterial table1;
  for (const Segment& seg : s.segments) {
    EXPECT_EQ(seg.material.youngs_modulus_Pa, table1.youngs_modulus_Pa);
    EXPECT_EQ(seg.material.diameter_m, 2.0e-3);
  }
}

TEST(ScenarioLoader, OmittedSectionsAndKeysTakeTheStructDefaults) {
  const Scenario s = parse_scenario(kBase, "test.yaml");
  const Environment env;
  EXPECT_EQ(s.environment.j2, env.j2);
  EXPECT_EQ(s.environment.drag, env.drag);
  EXPECT_EQ(s.environment.thermal, env.thermal);
  EXPECT_EQ(s.initial.tethers, InitialConditions::Tethers::equilibrium);
  EXPECT_EQ(s.initial.tether_temperature_K, 290.0);
  EXPECT_EQ(s.control.reel_controller, "none");
  EXPECT_EQ(s.bodies[1].drag_coefficient, 2.2);
  EXPECT_EQ(s.bodies[1].frontal_area_m2, 2700.0);
  EXPECT_EQ(s.segments[0].kelvin_voigt_time_s, 0.0);
  EXPECT_FALSE(s.segments[1].reel.has_value());
  const ActuatorLimits limits;
  ASSERT_TRUE(s.segments[2].reel.has_value());
  EXPECT_EQ(s.segments[2].reel->at_body, 3u);
  EXPECT_EQ(s.segments[2].reel->limits.max_rate_m_per_s, limits.max_rate_m_per_s);
  EXPECT_FALSE(s.orbit.epoch_utc.has_value());
  EXPECT_FALSE(s.orbit.sun_ecliptic_longitude_rad.has_value());
  ASSERT_TRUE(s.maneuver.has_value());
  const Maneuver m;
  EXPECT_EQ(s.maneuver->chi, m.chi);
  EXPECT_EQ(s.maneuver->alpha_per_s, m.alpha_per_s);
  EXPECT_FALSE(s.maneuver->target_g_level.has_value());
}

TEST(ScenarioLoader, UnitsAreConvertedToSI) {
  const std::string text = with(with(kBase, "  inclination_deg: 28.5\n",
                                     "  inclination_deg: 28.5\n  raan_deg: 45\n  argument_of_latitude_deg: -30\n"
                                     "  sun_ecliptic_longitude_deg: 90\n"),
                                "orbit:\n",
                                "initial:\n  libration_in_plane_deg: 10\n  libration_out_of_plane_deg: -5\n"
                                "  velocity_offsets_m_s: {elevator: [0.5, -0.25, 1e-3]}\norbit:\n");
  const Scenario s = parse_scenario(text, "test.yaml");
  EXPECT_DOUBLE_EQ(s.orbit.altitude_m, 450e3);
  EXPECT_DOUBLE_EQ(s.orbit.inclination_rad, 28.5 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(s.orbit.raan_rad, kPi / 4.0);
  EXPECT_DOUBLE_EQ(s.orbit.argument_of_latitude_rad, -kPi / 6.0);
  EXPECT_DOUBLE_EQ(*s.orbit.sun_ecliptic_longitude_rad, kPi / 2.0);
  EXPECT_DOUBLE_EQ(s.initial.libration_in_plane_rad, 10.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(s.initial.libration_out_of_plane_rad, -5.0 * kPi / 180.0);
  ASSERT_EQ(s.initial.velocity_offsets_m_per_s.count("elevator"), 1u);
  EXPECT_EQ(s.initial.velocity_offsets_m_per_s.at("elevator"), Eigen::Vector3d(0.5, -0.25, 1e-3));
}

// The centre-of-mass keys: read, defaulting off; a hold with no reel on the lowest segment is
// refused at the key.
TEST(ScenarioLoader, CentreOfMassKeys) {
  const Scenario plain = parse_scenario(kBase, "test.yaml");
  EXPECT_FALSE(plain.initial.centre_of_mass_at_station);
  EXPECT_FALSE(plain.control.centre_of_mass_hold);
  const std::string text = with(kBase, "simulation:\n",
                                "initial: {centre_of_mass_at_station: true}\ncontrol:\n"
                                "  centre_of_mass_hold: true\n  centre_of_mass_time_constant_s: 5000\nsimulation:\n");
  const Scenario held = parse_scenario(text, "test.yaml");
  EXPECT_TRUE(held.initial.centre_of_mass_at_station);
  EXPECT_TRUE(held.control.centre_of_mass_hold);
  EXPECT_EQ(held.control.centre_of_mass_time_constant_s, 5000.0);
  const std::string no_reel = with(text, "    reel: {at: station, max_rate_m_s: 1, max_acceleration_m_s2: 0.1}\n", "");
  expect_refused(no_reel, line_of(no_reel, "centre_of_mass_hold"), "control.centre_of_mass_hold",
                 "needs a reel on the lowest segment (lower_tether)");
}

// segments[].beads: 0 (massless) unless given, an integer 0..kMaxBeadsPerSegment.
TEST(ScenarioLoader, BeadsKey) {
  const Scenario plain = parse_scenario(kBase, "test.yaml");
  for (const auto& seg : plain.segments) EXPECT_EQ(seg.beads, 0u);
  const std::string ten = with(kBase, "    natural_length_m: 1000\n", "    natural_length_m: 1000\n    beads: 10\n");
  EXPECT_EQ(parse_scenario(ten, "test.yaml").segments[1].beads, 10u);
  const std::string half = with(kBase, "    natural_length_m: 1000\n", "    natural_length_m: 1000\n    beads: 2.5\n");
  expect_refused(half, line_of(half, "beads"), "segments[1].beads", "must be a whole number in [0, 200], got 2.5");
  const std::string many = with(kBase, "    natural_length_m: 1000\n", "    natural_length_m: 1000\n    beads: 201\n");
  expect_refused(many, line_of(many, "beads"), "segments[1].beads", "200");
}

// ---- the shipped scenarios: the paper's two runs --------------------------------------------

void expect_paper_system(const Scenario& s) {
  ASSERT_EQ(s.bodies.size(), 4u);
  const char* names[] = {"lower_platform", "station", "elevator", "upper_platform"};
  const double masses_kg[] = {10e3, 306e3, 5e3, 10e3};  // Description of the System
  const double areas_m2[] = {10.0, 2.7e3, 10.0, 10.0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.bodies[i].name, names[i]);
    EXPECT_EQ(s.bodies[i].mass_kg, masses_kg[i]);
    EXPECT_EQ(s.bodies[i].frontal_area_m2, areas_m2[i]);
    EXPECT_EQ(s.bodies[i].drag_coefficient, 2.2);
  }
  EXPECT_EQ(s.crawler_index(), std::optional<std::size_t>(2));
  EXPECT_EQ(s.bodies[2].crawler->max_rate_m_per_s, 2.0);
  EXPECT_EQ(s.bodies[2].crawler->max_acceleration_m_per_s2, 0.01);

  ASSERT_EQ(s.segments.size(), 3u);
  const char* segment_names[] = {"lower_tether", "upper_inner", "upper_outer"};
  const double natural_m[] = {10500.0, 1000.0, 9000.0};  // lower 10.5 km; elevator 1 km up; 10 km in all
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(s.segments[j].name, segment_names[j]);
    EXPECT_EQ(s.segments[j].lower, j);
    EXPECT_EQ(s.segments[j].upper, j + 1);
    EXPECT_EQ(s.segments[j].natural_length_m, std::optional<double>(natural_m[j]));
    EXPECT_FALSE(s.segments[j].stretched_length_m.has_value());
    const TetherMaterial& k = s.segments[j].material;  // Table 1
    EXPECT_EQ(k.youngs_modulus_Pa, 1.96e10);
    EXPECT_EQ(k.diameter_m, 2e-3);
    EXPECT_EQ(k.linear_density_kg_per_m, 4.85e-3);
    EXPECT_EQ(k.thermal_expansion_per_K, -2e-6);
    EXPECT_EQ(k.solar_absorptivity, 0.75);
    EXPECT_EQ(k.emissivity, 0.5);
    EXPECT_EQ(k.specific_heat_J_per_kgK, 2500.0);
  }
  ASSERT_TRUE(s.segments[0].reel.has_value());
  EXPECT_EQ(s.segments[0].reel->at_body, 1u);  // the lower reel, on the Station
  EXPECT_FALSE(s.segments[1].reel.has_value());
  ASSERT_TRUE(s.segments[2].reel.has_value());
  EXPECT_EQ(s.segments[2].reel->at_body, 3u);  // the upper reel, on the upper platform

  EXPECT_DOUBLE_EQ(s.orbit.altitude_m, 450e3);
  EXPECT_DOUBLE_EQ(s.orbit.inclination_rad, 28.5 * kDegToRad);
  EXPECT_DOUBLE_EQ(*s.orbit.sun_ecliptic_longitude_rad, 90.0 * kDegToRad);  // summer solstice
  EXPECT_FALSE(s.orbit.epoch_utc.has_value());
  EXPECT_EQ(s.initial.tethers, InitialConditions::Tethers::equilibrium);
  EXPECT_EQ(s.initial.tether_temperature_K, 290.0);
  EXPECT_EQ(s.simulation.control_rate_Hz, 10.0);
  EXPECT_EQ(s.simulation.integrator.method, IntegratorSettings::Method::rk4);
  EXPECT_EQ(s.simulation.integrator.step_s, 0.1);
  EXPECT_EQ(s.control.reel_controller, "paper");
  EXPECT_TRUE(s.control.longitudinal_damping);
  EXPECT_TRUE(s.control.in_plane_damping);
  EXPECT_EQ(s.control.damping_ratio, 0.9);           // "90% of the critical value"
  EXPECT_TRUE(s.initial.centre_of_mass_at_station);  // "maintain the system CM at the SML"
  EXPECT_TRUE(s.control.centre_of_mass_hold);
  EXPECT_EQ(s.control.centre_of_mass_time_constant_s, 1e4);
  EXPECT_TRUE(s.environment.j2);
  EXPECT_TRUE(s.environment.drag);
}

TEST(ShippedScenarios, StationKeepingIsThePapersFirstRun) {
  const std::string path = tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml";
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "station_keeping");
  EXPECT_EQ(s.source_file, path);
  expect_paper_system(s);
  EXPECT_TRUE(s.environment.thermal);
  EXPECT_EQ(s.simulation.duration_s, 20 * 5615.0);  // 20 orbits of 5615 s
  EXPECT_EQ(s.simulation.output_interval_s, 10.0);
  EXPECT_FALSE(s.maneuver.has_value());
}

TEST(ShippedScenarios, CrawlIsThePapersSecondRun) {
  const Scenario s = load_scenario(tecs::testing::source_dir().string() + "/scenarios/crawl_1km_to_5km.yaml");
  EXPECT_EQ(s.name, "crawl_1km_to_5km");
  expect_paper_system(s);
  EXPECT_FALSE(s.environment.thermal);  // "have been neglected"
  EXPECT_EQ(s.simulation.duration_s, 15000.0);
  EXPECT_EQ(s.simulation.output_interval_s, 1.0);
  ASSERT_TRUE(s.maneuver.has_value());
  const Maneuver& m = *s.maneuver;
  EXPECT_EQ(m.start_s, 1000.0);
  EXPECT_EQ(m.target_distance_m, std::optional<double>(5000.0));
  EXPECT_FALSE(m.target_g_level.has_value());
  EXPECT_EQ(m.alpha_per_s, 1e-3);
  EXPECT_EQ(m.gamma, 4.0);
  EXPECT_EQ(m.chi, 0.2);
  EXPECT_EQ(m.cutoff_m, 1.0);
  EXPECT_TRUE(m.compensate_center_of_mass);
}

// ---- the reader's helpers -------------------------------------------------------------------

TEST(YamlReader, BoundsDescribeThemselves) {
  EXPECT_EQ(Bounds::positive().describe("kg"), "> 0 kg");
  EXPECT_EQ(Bounds::at_least(100).describe("km"), ">= 100 km");
  EXPECT_EQ(Bounds::closed(0, 180).describe("deg"), "in [0, 180] deg");
  EXPECT_EQ(Bounds::open(0, 1).describe(""), "in (0, 1)");
  EXPECT_TRUE(Bounds::open(0, 1).contains(0.5));
  EXPECT_FALSE(Bounds::open(0, 1).contains(1.0));
  EXPECT_TRUE(Bounds::closed_open(0, 360).contains(0.0));
  EXPECT_FALSE(Bounds::closed_open(0, 360).contains(360.0));
}

TEST(YamlReader, DidYouMeanOnlyForCloseNames) {
  EXPECT_EQ(did_you_mean("mas_kg", {"name", "mass_kg"}), "; did you mean 'mass_kg'?");
  EXPECT_EQ(did_you_mean("altitude", {"altitude_km", "inclination_deg"}), "; did you mean 'altitude_km'?");
  EXPECT_EQ(did_you_mean("colour", {"name", "mass_kg"}), "");
}

TEST(YamlReader, IntegersAndPlusSigns) {
  YamlMap m(YamlNode::parse("n: +42\nx: +1.5\nbad: 4.5\n", "r.yaml"));
  EXPECT_EQ(m.integer_or("n", 0, Bounds::any(), ""), 42);
  EXPECT_EQ(m.number("x", Bounds::any(), ""), 1.5);
  EXPECT_THROW(m.integer_or("bad", 0, Bounds::any(), ""), YamlError);
  EXPECT_EQ(m.integer_or("absent", 7, Bounds::any(), ""), 7);
  EXPECT_NO_THROW(m.finish());
}

}  // namespace
}  // namespace tecs::core
