// The rules of a tick (engine/tick_engine.hpp): a command that fits is applied as it is; one
// that is late or does not fit is not, and the one in force is held; a row goes to the sink at
// every output interval.
#include <gtest/gtest.h>

#include <vector>

#include "tecs/engine/tick_engine.hpp"
#include "tecs/plant/sensor_actuator_mapping.hpp"
#include "test_scenarios.hpp"

namespace tecs::engine {
namespace {

// Counts rows and keeps the result.
class CountingSink final : public RunSink {
 public:
  void row(const plant::Plant& plant) override { row_ticks.push_back(plant.tick()); }
  void finish(const plant::Plant&, double, const core::RunResult& r) override { result = r; }
  void add_to_summary(const std::string& key, const nlohmann::json& value) override { summary[key] = value; }
  std::vector<std::int64_t> row_ticks;
  std::optional<core::RunResult> result;
  nlohmann::json summary = nlohmann::json::object();
};

core::Scenario chain() {
  core::Scenario sc = testing::paper_chain(2.0, 10.0, 0.05);
  sc.simulation.output_interval_s = 0.5;
  return sc;
}

core::ActuatorCommand command(const core::Scenario& sc, double lower_reel_m_per_s) {
  core::ActuatorCommand c;
  c.reel_rate_m_per_s.assign(sc.segments.size(), 0.0);
  c.reel_rate_m_per_s[0] = lower_reel_m_per_s;
  return c;
}

TEST(TickEngine, ACommandThatFitsIsAppliedAsItIs) {
  const core::Scenario sc = chain();
  plant::Plant plant(sc);
  TickEngine engine(plant, nullptr);
  const core::ActuatorCommand c = command(sc, 0.25);
  EXPECT_EQ(engine.advance(&c), CommandOutcome::applied);
  EXPECT_EQ(engine.applied().reel_rate_m_per_s[0], 0.25);
  EXPECT_EQ(engine.counts().held, 0);
}

TEST(TickEngine, ALateCommandHoldsTheOneInForce) {
  const core::Scenario sc = chain();
  plant::Plant plant(sc);
  TickEngine engine(plant, nullptr);
  const core::ActuatorCommand first = command(sc, 0.25);
  engine.advance(&first);
  EXPECT_EQ(engine.advance(nullptr), CommandOutcome::late);
  EXPECT_EQ(engine.applied().reel_rate_m_per_s[0], 0.25);
  EXPECT_EQ(engine.counts().late, 1);
  EXPECT_EQ(engine.counts().held, 1);
  EXPECT_EQ(plant.tick(), 2) << "the plant steps whatever the command";
}

TEST(TickEngine, ACommandThatDoesNotFitIsRefusedAndTheOneInForceHeld) {
  const core::Scenario sc = chain();
  plant::Plant plant(sc);
  TickEngine engine(plant, nullptr);
  const core::ActuatorCommand first = command(sc, 0.25);
  engine.advance(&first);
  core::ActuatorCommand no_reel = command(sc, 0.0);
  no_reel.reel_rate_m_per_s[1] = 0.5;  // upper_inner has no reel
  core::ActuatorCommand short_one = command(sc, 0.0);
  short_one.reel_rate_m_per_s.pop_back();
  core::ActuatorCommand not_finite = command(sc, std::nan(""));
  for (const auto* bad : {&no_reel, &short_one, &not_finite}) EXPECT_EQ(engine.advance(bad), CommandOutcome::refused);
  EXPECT_EQ(engine.applied().reel_rate_m_per_s, first.reel_rate_m_per_s);
  EXPECT_EQ(engine.counts().refused, 3);
  EXPECT_EQ(engine.counts().held, 3);
  const core::ActuatorCommand again = command(sc, -0.1);
  EXPECT_EQ(engine.advance(&again), CommandOutcome::applied);
  EXPECT_EQ(engine.applied().reel_rate_m_per_s[0], -0.1);
}

TEST(TickEngine, StepsExactlyAsThePlantDoesWithTheCommandApplied) {
  const core::Scenario sc = chain();
  plant::Plant by_engine(sc), by_hand(sc);
  TickEngine engine(by_engine, nullptr);
  const core::ActuatorCommand c = command(sc, 0.3);
  for (int k = 0; k < 10; ++k) {
    engine.advance(&c);
    by_hand.apply(plant::actuator_commands(c));
    by_hand.step();
  }
  ASSERT_EQ(by_engine.state().size(), by_hand.state().size());
  for (Eigen::Index i = 0; i < by_hand.state().size(); ++i) EXPECT_EQ(by_engine.state()[i], by_hand.state()[i]) << i;
}

TEST(TickEngine, ARowAtTheStartAndAtEveryOutputInterval) {
  const core::Scenario sc = chain();
  plant::Plant plant(sc);
  CountingSink sink;
  TickEngine engine(plant, &sink);
  engine.start();
  const core::ActuatorCommand c = command(sc, 0.0);
  while (!engine.done()) engine.advance(&c);
  EXPECT_EQ(sink.row_ticks, (std::vector<std::int64_t>{0, 5, 10, 15, 20}));
  engine.finish(0.1, core::RunResult::interrupted(20));
  ASSERT_TRUE(sink.result);
  EXPECT_EQ(sink.result->text(), "interrupted at tick 20");
}

TEST(TickEngine, TheFrameIsTheSensorsOfTheTickAboutToRun) {
  const core::Scenario sc = chain();
  plant::Plant plant(sc);
  TickEngine engine(plant, nullptr);
  const core::ActuatorCommand c = command(sc, 0.0);
  engine.advance(&c);
  engine.advance(&c);
  engine.sense();
  EXPECT_EQ(engine.frame().tick, 2);
  EXPECT_EQ(engine.frame().time_ns, 200'000'000);
  EXPECT_EQ(engine.frame().segments.size(), 3u);
}

}  // namespace
}  // namespace tecs::engine
