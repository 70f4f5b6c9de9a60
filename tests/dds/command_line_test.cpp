// What `tecs` says to a command line it cannot run: an unknown command is an error (status 2)
// naming it and the commands there are, also with --help after it; a log level it does not know
// is refused naming the option.
#include <gtest/gtest.h>

#include "process_helpers.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

TEST(CommandLine, AnUnknownCommandIsAnErrorEvenWithHelp) {
  const fs::path dir = fresh_dir("command_line_unknown");
  EXPECT_EQ(run_logged(kTecs + " nosuch --help", dir / "help.log", 30), 2);
  const std::string log = read_text(dir / "help.log");
  EXPECT_NE(log.find("no command nosuch"), std::string::npos) << log;
  EXPECT_NE(log.find("launch"), std::string::npos) << "the commands there are: " << log;
  EXPECT_EQ(run_logged(kTecs + " nosuch", dir / "bare.log", 30), 2) << read_text(dir / "bare.log");
  EXPECT_EQ(run_logged(kTecs + " --help", dir / "main.log", 30), 0) << read_text(dir / "main.log");
}

TEST(CommandLine, AnUnknownLogLevelIsRefusedNamingTheOption) {
  const fs::path dir = fresh_dir("command_line_level");
  const std::string scenario = (tecs::testing::source_dir() / "scenarios/station_keeping.yaml").string();
  EXPECT_NE(run_logged(kTecs + " sim " + scenario + " --out " + (dir / "sim").string() + " --log-level loud", dir / "sim.log", 30), 0);
  EXPECT_NE(read_text(dir / "sim.log").find("--log-level"), std::string::npos) << read_text(dir / "sim.log");
  EXPECT_NE(run_logged((bin_dir() / "tecs-plant").string() + " " + scenario + " --domain 1 --partition p --out " + (dir / "p").string() +
                           " --log-level loud",
                       dir / "plant.log", 30),
            0);
  EXPECT_NE(read_text(dir / "plant.log").find("--log-level"), std::string::npos) << read_text(dir / "plant.log");
}

}  // namespace
}  // namespace tecs::testing
