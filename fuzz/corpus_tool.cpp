// Makes the fuzzers' seeds from a real recording (fuzz/make_corpus.sh):
//   corpus_tool cdr FILE.mcap OUT    for each channel, its first 2 messages, each written to
//                                    OUT/TYPE_CHANNEL_N.bin as cdr_decoder_fuzz reads them: one
//                                    byte naming the struct type (its place among tecs.idl's
//                                    structs in name order), then the sample as DDS carried it
//   corpus_tool mcap FILE.mcap OUT   small recordings our writer makes of the first messages of
//                                    4 channels: each compression, whole, cut short (no summary,
//                                    the reader scans), and with one byte of a chunk changed
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "tecs/cdr/idl_schema.hpp"
#include "tecs/recording/mcap_reader.hpp"
#include "tecs/recording/mcap_writer.hpp"

namespace {
namespace rec = tecs::recording;

int cdr_seeds(const std::filesystem::path& file, const std::filesystem::path& out) {
  const int per_channel = 2;
  std::ifstream in(std::string(TECS_SOURCE_DIR) + "/idl/tecs.idl");
  std::stringstream text;
  text << in.rdbuf();
  const tecs::cdr::IdlSchema schema = tecs::cdr::IdlSchema::parse(text.str(), "tecs.idl");
  std::map<std::string, int> type_index;
  int i = 0;
  for (const auto& [name, s] : schema.structs()) type_index[name] = i++;
  std::filesystem::create_directories(out);
  tecs::recording::McapReader reader(file);
  std::map<std::uint16_t, int> written;
  int files = 0;
  reader.for_each_message({}, [&](const tecs::recording::MessageView& m) {
    if (!m.schema || written[m.channel.id] >= per_channel) return;
    const auto t = type_index.find(m.schema->name);
    if (t == type_index.end()) return;
    const std::string name = m.schema->name.substr(m.schema->name.rfind(':') + 1) + "_" + std::to_string(m.channel.id) + "_" +
                             std::to_string(written[m.channel.id]++) + ".bin";
    std::ofstream f(out / name, std::ios::binary);
    const char type = static_cast<char>(t->second);
    f.write(&type, 1);
    f.write(reinterpret_cast<const char*>(m.data.data()), static_cast<std::streamsize>(m.data.size()));
    ++files;
  });
  std::printf("%d seeds in %s\n", files, out.c_str());
  return files > 0 ? 0 : 1;
}

std::vector<char> bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& p, const std::vector<char>& b, std::size_t n) {
  std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(n));
}

int mcap_seeds(const std::filesystem::path& file, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  rec::McapReader reader(file);
  std::vector<rec::Message> kept;
  std::map<std::uint16_t, int> per_channel;
  reader.for_each_message({}, [&](const rec::MessageView& m) {
    if ((per_channel.size() < 4 || per_channel.count(m.channel.id)) && per_channel[m.channel.id] < 3) {
      ++per_channel[m.channel.id];
      kept.push_back(m.to_message());
    }
  });
  const std::string idl_excerpt = "module tecs { module msg { struct Stamp { long long tick; long long time_ns; }; }; };";
  int files = 0;
  for (const auto compression : {rec::Compression::none, rec::Compression::zstd, rec::Compression::lz4}) {
    const std::string stem = compression == rec::Compression::none ? "none" : std::string(rec::compression_name(compression));
    const std::filesystem::path whole = out / (stem + "_whole.mcap");
    {
      rec::WriterOptions o;
      o.compression = compression;
      o.chunk_size_bytes = 512;  // several chunks
      rec::McapWriter w(whole, o);
      std::map<std::uint16_t, std::uint16_t> channel;
      for (const auto& [id, c] : reader.channels()) {
        if (!per_channel.count(id)) continue;
        const auto s = reader.schemas().find(c.schema_id);
        const std::uint16_t schema =
            s == reader.schemas().end()
                ? 0
                : w.add_schema(s->second.name, s->second.encoding, std::as_bytes(std::span(idl_excerpt.data(), idl_excerpt.size())));
        channel[id] = w.add_channel(c.topic, c.message_encoding, schema, c.metadata);
      }
      for (const auto& m : kept) w.write(channel.at(m.channel_id), m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
      w.close();
    }
    std::vector<char> b = bytes_of(whole);
    write_bytes(out / (stem + "_cut.mcap"), b, b.size() * 2 / 3);
    b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x5a);
    write_bytes(out / (stem + "_changed_byte.mcap"), b, b.size());
    files += 3;
  }
  std::printf("%d seeds in %s\n", files, out.c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc != 4 || (mode != "cdr" && mode != "mcap")) {
    std::fprintf(stderr, "usage: corpus_tool cdr|mcap FILE.mcap OUT\n");
    return 2;
  }
  return mode == "cdr" ? cdr_seeds(argv[2], argv[3]) : mcap_seeds(argv[2], argv[3]);
}
