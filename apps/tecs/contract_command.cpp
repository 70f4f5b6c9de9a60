// tecs contract: the QoS every TECS topic's readers and writers are made with, as a Markdown
// table (docs/dds.md shows it; a test holds the document to this output): what a node of your
// own, on any vendor's DDS, must match.
#include <iostream>

#include "commands.hpp"
#include "tecs/dds/contract.hpp"

namespace tecs::apps {

CommandRunner add_contract_command(CLI::App& app) {
  app.add_subcommand("contract",
                     "Print the node contract's QoS, topic by topic (Markdown): reliability, durability, history, liveliness,\n"
                     "deadline and resource limits of this build's readers and writers, which a node of your own must match.\n"
                     "Example: tecs contract > contract.md");
  return [] {
    std::cout << dds::contract_table();
    return 0;
  };
}

}  // namespace tecs::apps
