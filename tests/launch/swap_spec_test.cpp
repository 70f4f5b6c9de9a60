// One --swap parser for tecs run and tecs launch (launch/swap_spec.hpp).
#include <gtest/gtest.h>

#include <stdexcept>

#include "tecs/launch/swap_spec.hpp"

namespace tecs::launch {
namespace {

TEST(SwapSpec, AnImplementationIsStartedAsItsOwnSource) {
  const auto swaps = parse_swaps({"30000:passive"}, {"reel-controller"});
  ASSERT_EQ(swaps.size(), 1u);
  EXPECT_EQ(swaps[0].tick, 30000);
  EXPECT_EQ(swaps[0].source, "reel-controller-passive");
  EXPECT_EQ(swaps[0].implementation, "passive");
}

TEST(SwapSpec, ASourceAlreadyInTheRunIsHandedBackTo) {
  const auto swaps = parse_swaps({"100:passive", "200:reel-controller", "300:reel-controller-passive"}, {"reel-controller"});
  ASSERT_EQ(swaps.size(), 3u);
  EXPECT_EQ(swaps[1].source, "reel-controller");
  EXPECT_TRUE(swaps[1].implementation.empty());
  EXPECT_EQ(swaps[2].source, "reel-controller-passive");
  EXPECT_TRUE(swaps[2].implementation.empty()) << "started once, at tick 100";
}

TEST(SwapSpec, TheStandbyIsASourceOfTheRunWhenThereIsOne) {
  EXPECT_TRUE(parse_swaps({"5:reel-controller-standby"}, {"reel-controller", "reel-controller-standby"})[0].implementation.empty());
  EXPECT_EQ(parse_swaps({"5:reel-controller-standby"}, {"reel-controller"})[0].source, "reel-controller-reel-controller-standby");
}

TEST(SwapSpec, MalformedOnesAreRefusedNamingTheOption) {
  for (const char* bad : {"30000:", ":passive", "-5:passive", "passive", "x:passive", ""}) {
    try {
      parse_swaps({bad}, {"reel-controller"});
      ADD_FAILURE() << bad << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--swap ") + bad + ": expected TICK:CONTROLLER"), std::string::npos) << e.what();
    }
  }
}

TEST(SwapSpec, AnImplementationStartedTwiceIsRefused) {
  EXPECT_THROW(parse_swaps({"10:passive", "20:passive"}, {"reel-controller"}), std::invalid_argument);
}

}  // namespace
}  // namespace tecs::launch
