// The libraries match the processes, checked from the built binaries (their symbol tables, by
// binutils' nm): the controller nodes hold no plant code, the plant node no control law, no
// node the in-process loop. A positive check beside each (the node's own library is there)
// shows that the symbols are read at all.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "process_helpers.hpp"

namespace tecs::testing {
namespace {

// Every defined symbol of the binary, demangled, one per line.
std::string symbols_of(const std::string& binary) {
  const fs::path dir = fresh_dir("binary_contents_" + binary);
  const fs::path out = dir / "symbols.txt";
  const int status = run_logged("nm -C --defined-only " + (bin_dir() / binary).string(), out, 60);
  EXPECT_EQ(status, 0) << read_text(out);
  return read_text(out);
}

std::size_t count_of(const std::string& symbols, const std::string& prefix) {
  std::size_t n = 0;
  for (std::size_t at = symbols.find(prefix); at != std::string::npos; at = symbols.find(prefix, at + 1)) ++n;
  return n;
}

TEST(BinaryContents, TheControllerNodesHoldNoPlantCode) {
  for (const std::string node : {"tecs-reel-controller", "tecs-crawler"}) {
    const std::string s = symbols_of(node);
    EXPECT_GT(count_of(s, "tecs::controllers::"), 0u) << node << ": no control law?";
    EXPECT_GT(count_of(s, "tecs::exec::"), 0u) << node << ": no executive?";
    EXPECT_EQ(count_of(s, "tecs::plant::"), 0u) << node << " holds plant code";
    EXPECT_EQ(count_of(s, "tecs::loop::"), 0u) << node << " holds the in-process loop";
  }
}

TEST(BinaryContents, ThePlantNodeHoldsNoControlLaw) {
  const std::string s = symbols_of("tecs-plant");
  EXPECT_GT(count_of(s, "tecs::plant::Plant::step"), 0u);
  EXPECT_GT(count_of(s, "tecs::exec::RateGroup::"), 0u);
  EXPECT_EQ(count_of(s, "tecs::controllers::"), 0u) << "tecs-plant holds control-law code";
  EXPECT_EQ(count_of(s, "tecs::loop::"), 0u) << "tecs-plant holds the in-process loop";
}

// Every node checks its DDS Security credentials (tecs::credentials); making keystores
// (tecs::keystore, the CA keys' work) is the tecs tool's alone.
TEST(BinaryContents, NodesCheckCredentialsAndOnlyTecsMakesKeystores) {
  for (const std::string node : {"tecs-plant", "tecs-reel-controller", "tecs-crawler", "tecs-recorder"}) {
    const std::string s = symbols_of(node);
    EXPECT_GT(count_of(s, "tecs::security::node_credentials"), 0u) << node << " does not check its credentials";
    EXPECT_EQ(count_of(s, "tecs::security::init_keystore"), 0u) << node << " holds the keystore maker";
    EXPECT_EQ(count_of(s, "tecs::security::add_node"), 0u) << node << " holds the keystore maker";
  }
  EXPECT_GT(count_of(symbols_of("tecs"), "tecs::security::init_keystore"), 0u);
}

// Sweeps (tecs::sweep) are the tecs tool's: no node holds them.
TEST(BinaryContents, OnlyTecsRunsSweeps) {
  for (const std::string node : {"tecs-plant", "tecs-reel-controller", "tecs-crawler", "tecs-recorder"}) {
    EXPECT_EQ(count_of(symbols_of(node), "tecs::sweep::"), 0u) << node << " holds the sweep library";
  }
  EXPECT_GT(count_of(symbols_of("tecs"), "tecs::sweep::run_sweep"), 0u);
}

}  // namespace
}  // namespace tecs::testing
