// Sweep files: grid and random expansion (counts, order, seeds reproducible), ranges, and every
// refusal naming the file, line and key.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "tecs/core/yaml_reader.hpp"
#include "tecs/sweep/key_path.hpp"
#include "tecs/sweep/sweep_file.hpp"
#include "tree_paths.hpp"

namespace tecs::sweep {
namespace {

const std::string kFolder = tecs::testing::source_dir().string() + "/scenarios/sweeps";

SweepFile parse(const std::string& body) { return parse_sweep_file("base: ../crawl_1km_to_5km.yaml\n" + body, "test.yaml", kFolder); }

//! The refusal of `body` (after a base line): its what().
std::string refusal(const std::string& body) {
  try {
    parse(body);
  } catch (const core::YamlError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::vector<std::string> values_of(const std::vector<SweepCase>& cases, std::size_t axis) {
  std::vector<std::string> v;
  v.reserve(cases.size());
  for (const auto& c : cases) v.push_back(c.settings[axis].value);
  return v;
}

TEST(SweepFile, GridIsEveryCombinationFirstAxisSlowest) {
  const SweepFile s = parse(
      "axes:\n"
      "  - key: maneuver.alpha_per_s\n    values: [5.0e-4, 1.0e-3]\n"
      "  - key: maneuver.gamma\n    values: [2, 4, 6]\n"
      "  - key: control.reel_controller\n    values: [paper, passive]\n");
  EXPECT_EQ(s.mode, SweepMode::grid);
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.base_scenario, tecs::testing::source_dir().string() + "/scenarios/crawl_1km_to_5km.yaml");
  const auto cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 12u);
  ASSERT_EQ(case_count(s), 12u);
  // Case 7 = (1, 0, 1) in mixed radix (2, 3, 2): alpha 1.0e-3, gamma 2, passive.
  EXPECT_EQ(cases[7].index, 7u);
  EXPECT_EQ(cases[7].settings,
            (std::vector<Setting>{{"maneuver.alpha_per_s", "1.0e-3"}, {"maneuver.gamma", "2"}, {"control.reel_controller", "passive"}}));
  EXPECT_EQ(values_of(cases, 2), (std::vector<std::string>{"paper", "passive", "paper", "passive", "paper", "passive", "paper", "passive",
                                                           "paper", "passive", "paper", "passive"}));
  std::set<std::vector<std::string>> distinct;
  for (const auto& c : cases) distinct.insert({c.settings[0].value, c.settings[1].value, c.settings[2].value});
  EXPECT_EQ(distinct.size(), 12u);  // every combination once
}

TEST(SweepFile, GridRangesByCountStepAndLog) {
  const SweepFile s = parse(
      "axes:\n"
      "  - key: maneuver.gamma\n    range: {from: 2, to: 6, count: 5}\n"
      "  - key: maneuver.chi\n    range: {from: 0.1, to: 0.3, step: 0.1}\n"
      "  - key: maneuver.alpha_per_s\n    range: {from: 1.0e-4, to: 1.0e-2, count: 3, log: true}\n"
      "  - key: maneuver.cutoff_m\n    range: {from: 1, to: 1000, step: 10, log: true}\n");
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"2", "3", "4", "5", "6"}));
  ASSERT_EQ(s.axes[1].values.size(), 3u);  // 0.1, 0.2, 0.30000000000000004: the end within 1e-9 step counts
  EXPECT_EQ(s.axes[1].values[0], "0.1");
  EXPECT_EQ(s.axes[1].values[1], "0.2");
  EXPECT_NEAR(std::stod(s.axes[1].values[2]), 0.3, 1e-15);
  ASSERT_EQ(s.axes[2].values.size(), 3u);
  EXPECT_NEAR(std::stod(s.axes[2].values[1]), 1e-3, 1e-18);  // the geometric mean of the ends
  EXPECT_EQ(s.axes[2].values[2], "0.01");                    // the end exactly as written
  EXPECT_EQ(s.axes[3].values.size(), 4u);                    // 1, 10, 100, 1000
  EXPECT_NEAR(std::stod(s.axes[3].values[3]), 1000.0, 1e-9);
  EXPECT_EQ(case_count(s), 5u * 3u * 3u * 4u);
}

TEST(SweepFile, NumbersReadBackExactly) {
  for (double x : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -2.5}) EXPECT_EQ(std::stod(number_text(x)), x) << number_text(x);
  EXPECT_EQ(number_text(0.001), "0.001");
}

const char* kRandom =
    "mode: random\nseed: 7\nsamples: SAMPLES\n"
    "axes:\n"
    "  - key: maneuver.alpha_per_s\n    range: {from: 5.0e-4, to: 2.0e-3}\n"
    "  - key: maneuver.cutoff_m\n    range: {from: 0.1, to: 10, log: true}\n"
    "  - key: maneuver.gamma\n    values: [2, 4, 6]\n";

std::string random_file(int samples, int seed = 7) {
  std::string t = kRandom;
  t.replace(t.find("SAMPLES"), 7, std::to_string(samples));
  t.replace(t.find("seed: 7"), 7, "seed: " + std::to_string(seed));
  return t;
}

TEST(SweepFile, RandomSampleIsReproducibleAndExtendsWithItsSize) {
  const auto a = expand_cases(parse(random_file(200)));
  const auto b = expand_cases(parse(random_file(200)));
  const auto small = expand_cases(parse(random_file(20)));
  const auto other = expand_cases(parse(random_file(200, 8)));
  ASSERT_EQ(a.size(), 200u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].settings, b[i].settings) << "case " << i;  // the same seed, the same sample
    if (i < small.size()) {
      EXPECT_EQ(a[i].settings, small[i].settings) << "case " << i;  // a larger sample extends a smaller
    }
  }
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i].settings[0] == other[i].settings[0];
  EXPECT_EQ(same, 0u) << "another seed draws other values";
}

// The draws fill their ranges as the distributions say: uniform alpha (mean of 200 draws within
// 4 standard errors of the mid-range, sd of the mean = range/sqrt(12*200)), log-uniform cutoff
// (mean of log10 near 0, the log mid-range), and each listed gamma about a third of the time.
TEST(SweepFile, RandomDrawsFollowTheirDistributions) {
  const auto cases = expand_cases(parse(random_file(2000)));
  double sum = 0.0, log_sum = 0.0;
  std::map<std::string, int> gammas;
  for (const auto& c : cases) {
    const double alpha = std::stod(c.settings[0].value), cutoff = std::stod(c.settings[1].value);
    ASSERT_GE(alpha, 5.0e-4);
    ASSERT_LE(alpha, 2.0e-3);
    ASSERT_GE(cutoff, 0.1 * (1 - 1e-12));
    ASSERT_LE(cutoff, 10.0 * (1 + 1e-12));
    sum += alpha;
    log_sum += std::log10(cutoff);
    ++gammas[c.settings[2].value];
  }
  const double n = static_cast<double>(cases.size());
  EXPECT_NEAR(sum / n, 1.25e-3, 4.0 * 1.5e-3 / std::sqrt(12.0 * n));
  EXPECT_NEAR(log_sum / n, 0.0, 4.0 * 2.0 / std::sqrt(12.0 * n));
  ASSERT_EQ(gammas.size(), 3u);
  for (const auto& [g, count] : gammas) EXPECT_NEAR(count / n, 1.0 / 3.0, 4.0 * std::sqrt(2.0 / 9.0 / n)) << g;
}

TEST(SweepFile, RefusalsNameTheLineAndKey) {
  const std::string axis = "axes:\n  - key: maneuver.gamma\n    values: [2, 4]\n";
  EXPECT_EQ(refusal("axes: []\n"), "test.yaml:2:7: axes: a sweep needs at least one axis");
  EXPECT_EQ(refusal("axes:\n  - key: maneuver.gamma\n    values: []\n"),
            "test.yaml:4:13: axes[0].values: an axis needs at least one value");
  EXPECT_NE(refusal(axis + "seeds: 3\n").find("test.yaml:5:1: seeds: unknown key; did you mean 'seed'?"), std::string::npos)
      << refusal(axis + "seeds: 3\n");
  EXPECT_NE(refusal(axis + "seed: 3\n").find("test.yaml:5:7: seed: only a random sample"), std::string::npos);
  EXPECT_NE(refusal("mode: random\nsamples: 3\n" + axis).find("seed: missing required key"), std::string::npos);
  EXPECT_NE(refusal(axis + "  - key: maneuver.gamma\n    values: [6]\n").find("test.yaml:5:5: axes[1]: key maneuver.gamma is swept twice"),
            std::string::npos);
  EXPECT_NE(
      refusal("axes:\n  - key: maneuver.gamma\n    range: {from: 1, to: 2, count: 2, step: 1}\n").find("exactly one of count and step"),
      std::string::npos);
  EXPECT_NE(refusal("axes:\n  - key: maneuver.gamma\n    range: {from: 1, to: 2}\n").find("axes[0].range.count"), std::string::npos);
  EXPECT_NE(refusal("axes:\n  - key: maneuver.gamma\n    values: [2]\n    range: {from: 1, to: 2, count: 2}\n")
                .find("exactly one of values and range"),
            std::string::npos);
  EXPECT_NE(refusal("axes:\n  - key: maneuver..gamma\n    values: [2]\n").find("test.yaml:3:10: axes[0].key: key 'maneuver..gamma'"),
            std::string::npos);
  EXPECT_NE(refusal("axes:\n  - key: maneuver.gamma\n    values: [[2, 3]]\n").find("a value must be a single number or name"),
            std::string::npos);
  EXPECT_NE(
      refusal("axes:\n  - key: maneuver.gamma\n    range: {from: 0, to: 2, count: 3, log: true}\n").find("log range needs from and to > 0"),
      std::string::npos);
  EXPECT_NE(refusal("mode: random\nseed: 1\nsamples: 2\naxes:\n  - key: maneuver.gamma\n    range: {from: 1, to: 2, count: 2}\n")
                .find("a random sample draws from the range: no count or step"),
            std::string::npos);
  EXPECT_NE(refusal("mode: grid\naxes:\n  - key: x\n    range: {from: 0, to: 1, step: -1}\n").find("does not lead from 0 to 1"),
            std::string::npos);
  // The grid's size is bounded before anything is made: 1e4 x 1e4 x 1e4.
  const std::string big =
      "axes:\n  - key: a\n    range: {from: 1, to: 10000, count: 10000}\n  - key: b\n    range: {from: 1, to: 10000, count: 10000}\n";
  EXPECT_NE(refusal(big).find("the grid has 1e+08 cases, more than 1000000"), std::string::npos) << refusal(big);
  try {
    parse_sweep_file("base: nowhere.yaml\naxes:\n  - key: a\n    values: [1]\n", "x.yaml", kFolder);
    FAIL() << "accepted a missing base";
  } catch (const core::YamlError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:1:7: base: no scenario file " + kFolder + "/nowhere.yaml"), std::string::npos) << e.what();
  }
}

TEST(KeyPath, ReadsNamesIndicesAndElementNames) {
  const auto steps = parse_key_path("bodies[elevator].crawler.max_speed_m_s");
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].name, "bodies");
  EXPECT_EQ(steps[0].element, "elevator");
  EXPECT_FALSE(steps[0].index);
  EXPECT_EQ(steps[1].name, "crawler");
  EXPECT_EQ(parse_key_path("segments[2].natural_length_m")[0].index, 2u);
  for (const char* bad : {"", ".a", "a.", "a[", "a[]", "a[1]b", "a b", "a[x y]"}) {
    EXPECT_THROW(parse_key_path(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace tecs::sweep
