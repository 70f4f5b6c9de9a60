// `tecs export FILE --csv DIR`: every topic of a recording to CSV, decoded by the omgidl
// schema the recording stores (so a recording made by another build still exports).
//
// One file per topic and instance: DIR/<topic>[.<key>_<value>].csv, `/` in the topic becoming
// `_` (tecs_SensorFrame.csv, tecs_SegmentTelemetry.segment_0.csv, tecs_NodeStatus.node_plant.csv).
// Columns: log_time_ns (the MCAP log time: sim time [ns]), then one per field, named by its path
// (stamp.tick, stamp.time_ns, segment, tension_N, position_m[0], reel_rate_m_per_s[2], ...):
// the unit is the name's suffix, as in tecs.idl (_N, _m, _m_per_s, _K, _ns, _rad_per_s;
// none for counts, indices, flags and enums). A fixed array or a sequence gives one column
// per element; a sequence's columns go up to its longest sample (cells of shorter ones stay
// empty). Rows are in log-time order. Doubles are written with 17 significant digits, which
// read back to the same bits; booleans as 0/1; strings quoted when needed (RFC 4180).
// DIR/export.json lists the files with their topic, instance, rows and columns.
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "recording_decoders.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"

namespace tecs::apps {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string file;
  std::string csv_dir;
  std::vector<std::string> topics;
};

std::string sanitize(std::string_view s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

std::string csv_cell(const cdr::Value& v) {
  if (v.kind != cdr::Value::Kind::text) return v.to_string();
  if (v.s.find_first_of(",\"\n\r") == std::string::npos) return v.s;
  std::string q = "\"";
  for (char c : v.s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The columns of one topic, in the order its fields come; a path first seen later (a longer
// sequence) goes right after the path that precedes it in its sample.
struct Columns {
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> index;
  void add(const std::vector<cdr::Field>& fields) {
    std::size_t prev = 0;  // position after the previous field's column
    for (const auto& f : fields) {
      if (auto it = index.find(f.path); it != index.end()) {
        prev = it->second + 1;
        continue;
      }
      names.insert(names.begin() + static_cast<std::ptrdiff_t>(prev), f.path);
      index.clear();
      for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = i;
      ++prev;
    }
  }
};

// The instance of a keyed sample: ".segment_0" (empty for keyless topics).
std::string instance_suffix(const cdr::CdrDecoder& d, const std::vector<cdr::Field>& fields) {
  std::string s;
  for (const auto& key : d.key_paths()) {
    for (const auto& f : fields) {
      if (f.path == key || f.path.rfind(key + ".", 0) == 0 || f.path.rfind(key + "[", 0) == 0) {
        s += "." + sanitize(f.path) + "_" + sanitize(f.value.to_string());
      }
    }
  }
  return s;
}

struct OutFile {
  std::string topic, instance;
  fs::path path;
  std::ofstream out;
  std::uint64_t rows = 0;
};

// --topics that the recording does not have: refused, naming those it has (an empty export
// would look like a recording without samples).
void refuse_absent_topics(const ExportOptions& opt, const recording::McapReader& reader, const std::map<std::string, Columns>& columns) {
  std::set<std::string> recorded;
  for (const auto& [id, channel] : reader.channels()) recorded.insert(channel.topic);
  for (const auto& t : opt.topics) {
    if (columns.count(t)) continue;
    std::string names;
    for (const auto& r : recorded) names += (names.empty() ? "" : ", ") + r;
    throw std::invalid_argument("--topics " + t + ": " + (recorded.count(t) ? "no message of it in " : "no such topic in ") + opt.file +
                                " (its topics: " + names + ")");
  }
}

int run_export(const ExportOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  recording::McapReader reader = open_recording(opt.file, "tecs export");
  RecordingDecoders decoders(opt.file);
  recording::MessageFilter filter;
  filter.topics = opt.topics;
  std::vector<cdr::Field> fields;

  // Pass 1: the columns of every topic.
  std::map<std::string, Columns> columns;
  std::uint64_t messages = 0;
  auto error = reader.for_each_message(filter, [&](const recording::MessageView& m) {
    decoders.decode(m, fields);
    columns[m.channel.topic].add(fields);
    ++messages;
  });
  if (error) exec::log::warn("{}", error->to_string());
  refuse_absent_topics(opt, reader, columns);

  // Pass 2: the rows, one file per topic and instance.
  fs::create_directories(opt.csv_dir);
  std::map<std::string, std::unique_ptr<OutFile>> files;
  std::vector<std::string> cells;
  std::string line;
  (void)reader.for_each_message(filter, [&](const recording::MessageView& m) {
    decoders.decode(m, fields);
    const Columns& cols = columns.at(m.channel.topic);
    const std::string name = sanitize(m.channel.topic) + instance_suffix(decoders.decoder(m), fields);
    auto& f = files[name];
    if (!f) {
      f = std::make_unique<OutFile>();
      f->topic = m.channel.topic;
      f->instance = name.substr(sanitize(m.channel.topic).size());
      if (!f->instance.empty()) f->instance.erase(0, 1);
      f->path = fs::path(opt.csv_dir) / (name + ".csv");
      f->out.open(f->path);
      if (!f->out) throw std::runtime_error("cannot write " + f->path.string());
      f->out << "log_time_ns";
      for (const auto& c : cols.names) f->out << ',' << c;
      f->out << '\n';
    }
    cells.assign(cols.names.size(), std::string());
    for (const auto& fl : fields) cells[cols.index.at(fl.path)] = csv_cell(fl.value);
    line = std::to_string(m.log_time_ns);
    for (const auto& c : cells) {
      line += ',';
      line += c;
    }
    line += '\n';
    f->out << line;
    ++f->rows;
  });

  nlohmann::json index;
  index["recording"] = opt.file;
  for (auto& [name, f] : files) {
    f->out.close();
    if (!f->out) throw std::runtime_error("cannot write " + f->path.string());
    index["files"].push_back({{"file", f->path.filename().string()},
                              {"topic", f->topic},
                              {"instance", f->instance},
                              {"rows", f->rows},
                              {"columns", columns.at(f->topic).names.size() + 1}});
  }
  std::ofstream(fs::path(opt.csv_dir) / "export.json") << index.dump(2) << "\n";
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  exec::say("tecs export: {}: {} messages of {} topics to {} CSV files in {} ({:.3f} s, {} messages/s)", opt.file, messages, columns.size(),
            files.size(), opt.csv_dir, wall_s, static_cast<std::uint64_t>(wall_s > 0 ? static_cast<double>(messages) / wall_s : 0.0));
  // A recording cut short (recorder killed) exports what its complete chunks hold.
  return error && reader.data_complete() ? 1 : 0;
}

}  // namespace

CommandRunner add_export_command(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export",
                                 "Export every topic of a recording to CSV (one file per topic and instance; columns named by\n"
                                 "field path, units in the names), decoded by the IDL schema stored in the recording.\n"
                                 "Example: tecs export out/crawl/recording.mcap --csv out/crawl/csv");
  cmd->add_option("file", opt->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  cmd->add_option("--csv", opt->csv_dir, "Folder for the CSV files (created)")->required();
  cmd->add_option("--topics", opt->topics, "Only these topics (default: all)");
  return [opt] { return run_export(*opt); };
}

}  // namespace tecs::apps
