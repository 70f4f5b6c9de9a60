// The conformance run's faults and the judge of an answer (conform/fault_plan.hpp), no DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tecs/conform/conform_report.hpp"
#include "tecs/conform/fault_plan.hpp"

namespace tecs::conform {
namespace {

TEST(FaultPlan, OneFaultOfEachKindSpreadOverTheRun) {
  const FaultPlan with(1000, true);
  EXPECT_EQ(with.at(250), Fault::nan_measurement);
  EXPECT_EQ(with.at(500), Fault::segment_too_few);
  EXPECT_EQ(with.at(750), Fault::no_guidance);
  EXPECT_EQ(with.at(875), Fault::stale_guidance);
  int faulted = 0;
  for (int k = 0; k < 1000; ++k) faulted += with.at(k) != Fault::none;
  EXPECT_EQ(faulted, 4);
  const FaultPlan without(1000, false);
  EXPECT_EQ(without.tick_of(Fault::no_guidance), -1) << "no guidance to leave out";
  EXPECT_THROW(FaultPlan(39, true), std::invalid_argument);
}

Answer answer(std::int64_t tick, double rate, dds::CommandOrigin origin = dds::CommandOrigin::computed) {
  Answer a;
  a.command.tick = tick;
  a.command.reel_rate_m_per_s = {rate, 0.0};
  a.time_ns = tick * 100'000'000;
  a.origin = origin;
  return a;
}

TEST(Judge, AGoodTicksAnswerIsStampedSizedFiniteAndComputed) {
  EXPECT_FALSE(judge(answer(5, 0.1), 5, 500'000'000, 2, Fault::none, nullptr));
  EXPECT_EQ(*judge(answer(4, 0.1), 5, 500'000'000, 2, Fault::none, nullptr), "tick 5: stamped tick 4");
  EXPECT_EQ(*judge(answer(5, 0.1), 5, 500'000'000, 3, Fault::none, nullptr), "tick 5: 2 reel rates for 3 segments");
  EXPECT_NE(judge(answer(5, std::nan("")), 5, 500'000'000, 2, Fault::none, nullptr)->find("not finite"), std::string::npos);
  EXPECT_EQ(*judge(answer(5, 0.1, dds::CommandOrigin::held), 5, 500'000'000, 2, Fault::none, nullptr),
            "tick 5: COMMAND_HELD with inputs that were good");
}

TEST(Judge, AFaultyTicksAnswerIsTheLastCommandHeld) {
  const Answer before = answer(4, 0.1);
  EXPECT_FALSE(judge(answer(5, 0.1, dds::CommandOrigin::held), 5, 500'000'000, 2, Fault::nan_measurement, &before));
  EXPECT_NE(judge(answer(5, 0.1), 5, 500'000'000, 2, Fault::nan_measurement, &before)->find("COMMAND_COMPUTED from a faulty input"),
            std::string::npos);
  EXPECT_NE(judge(answer(5, 0.2, dds::CommandOrigin::held), 5, 500'000'000, 2, Fault::no_guidance, &before)->find("not the last command"),
            std::string::npos);
}

TEST(ConformReport, PassesOnlyWithoutAFailureAndSaysEachCheckOnALine) {
  ConformReport r;
  r.set(Check::answers, Verdict::pass, "1000 of 1000");
  r.set(Check::endpoints, Verdict::pass, "matched");
  r.set(Check::missing_input_held, Verdict::skipped, "no crawler");
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.lines().front(), "PASS endpoints: matched") << "in the checks' order";
  r.set(Check::answers, Verdict::fail, "tick 3: stamped tick 2");
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.json()["checks"][1]["verdict"], "FAIL");
}

}  // namespace
}  // namespace tecs::conform
