// The node contract's QoS table (docs/dds.md, QoS): every topic's readers and writers, made as
// the nodes make them (dds::Reader, dds::Writer), have exactly the QoS the table is generated
// from (dds::endpoint_qos, from qos.hpp's profiles); and the table in docs/dds.md is the one
// `tecs contract` prints, so that neither can go stale.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tecs/dds/contract.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/topics.hpp"
#include "test_domain.hpp"
#include "tree_paths.hpp"

namespace tecs::dds {
namespace {

// The QoS the entity was made with, as the contract reads it.
EndpointQos qos_of(dds_entity_t entity, Endpoint end) {
  dds_qos_t* q = dds_create_qos();
  EXPECT_EQ(dds_get_qos(entity, q), DDS_RETCODE_OK);
  const EndpointQos read = read_qos(q, end);
  dds_delete_qos(q);
  return read;
}

template <typename T>
void expect_made_as_the_contract_says(const Domain& domain) {
  const Writer<T> writer(domain);
  const Reader<T> reader(domain);
  EXPECT_TRUE(qos_of(writer.handle(), Endpoint::writer) == endpoint_qos(TopicTraits<T>::profile, Endpoint::writer)) << TopicTraits<T>::name;
  EXPECT_TRUE(qos_of(reader.handle(), Endpoint::reader) == endpoint_qos(TopicTraits<T>::profile, Endpoint::reader)) << TopicTraits<T>::name;
}

TEST(Contract, EveryTopicsReadersAndWritersAreMadeWithTheTablesQos) {
  const Domain& domain = testing::private_test_domain("contract-");
#define TECS_EXPECT(TYPE, NAME, PROFILE, CADENCE) expect_made_as_the_contract_says<TYPE>(domain);
  TECS_TOPICS(TECS_EXPECT)
#undef TECS_EXPECT
}

// What docs/dds.md says a foreign node must match, for the cases the contract had wrong or
// left unsaid: sensors transient-local, writers' history 1000 and readers' 4, the config
// topics' liveliness (infinite: a reader asking for 2 s would not match), requests KEEP_ALL.
TEST(Contract, TheProfilesSayWhatTheDocumentSays) {
  const EndpointQos frame_writer = endpoint_qos(QosProfile::telemetry, Endpoint::writer);
  EXPECT_EQ(frame_writer.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(frame_writer.depth, kWriterHistoryDepth);
  EXPECT_EQ(endpoint_qos(QosProfile::guidance, Endpoint::reader).depth, kTickReaderDepth);
  EXPECT_EQ(endpoint_qos(QosProfile::command, Endpoint::reader).durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(endpoint_qos(QosProfile::config, Endpoint::writer).lease_ns, DDS_INFINITY);
  EXPECT_EQ(endpoint_qos(QosProfile::request, Endpoint::reader).history, DDS_HISTORY_KEEP_ALL);
  EXPECT_EQ(endpoint_qos(QosProfile::heartbeat, Endpoint::writer).reliability, DDS_RELIABILITY_BEST_EFFORT);
}

// docs/dds.md holds the table between its two markers, as `tecs contract` prints it.
TEST(Contract, TheDocumentsTableIsTheOneTheCodeMakes) {
  std::ifstream in(testing::source_dir() / "docs" / "dds.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- contract table: the output of `tecs contract` (tests/dds/contract_test.cpp) -->\n";
  const std::string end = "<!-- end of the contract table -->";
  const auto from = doc.find(begin), to = doc.find(end);
  ASSERT_NE(from, std::string::npos) << "docs/dds.md has no contract table";
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), contract_table())
      << "docs/dds.md's contract table is stale: replace it with the output of `tecs contract`";
}

}  // namespace
}  // namespace tecs::dds
