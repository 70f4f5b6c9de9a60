#include "tecs/launch/run_reports.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include "tecs/core/node_names.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::launch {

namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(in, nullptr, false);
}

std::string period_errors_line(const nlohmann::json& g) {
  const auto& e = g["period_error_ns"];
  char text[256];
  std::snprintf(text, sizeof text, "period error median %.1f us, p99 %.1f us, max %.1f us", e.value("median", 0.0) * 1e-3,
                e.value("p99", 0.0) * 1e-3, e.value("max", 0.0) * 1e-3);
  return text;
}

}  // namespace

bool gather_rate_groups(const fs::path& out) {
  const fs::path rate_group = out / "rate_group.json";
  nlohmann::json rg = read_json(rate_group);
  if (rg.is_discarded()) return true;  // the plant did not get as far as writing it: its own message says why
  std::error_code no_matter;
  for (const auto& entry : fs::directory_iterator(out / "rate_groups", no_matter)) {
    const nlohmann::json node = read_json(entry.path());
    if (!node.is_discarded() && node.contains("node")) rg["nodes"][node["node"].get<std::string>()] = node;
  }
  try {
    core::write_text_file_atomically(rate_group, rg.dump(2) + "\n");
    return true;
  } catch (const std::exception& e) {  // a full disk: the plant's own rate_group.json stays
    exec::log::error("{}", e.what());
    return false;
  }
}

std::string lost_data_reason(const fs::path& out) {
  const nlohmann::json rec = read_json(out / "recording.json");
  if (!rec.is_discarded() && rec.contains("write_error")) return "recording.mcap: " + rec["write_error"].get<std::string>();
  if (!rec.is_discarded() && rec.value("lost", 0) > 0) return "its recording lost samples (recording.json)";
  const nlohmann::json summary = read_json(out / "summary.json");
  if (!summary.is_discarded()) return summary.value("status", std::string("?"));
  return "a file could not be written (logs/plant.log)";
}

nlohmann::json handovers_of(const fs::path& rate_group) {
  const nlohmann::json rg = read_json(rate_group);
  return !rg.is_discarded() && rg.contains("handovers") ? rg["handovers"] : nlohmann::json::array();
}

bool recording_lost(const fs::path& out) {
  const nlohmann::json j = read_json(out / "recording.json");
  return !j.is_discarded() && j.value("lost", 0) > 0;
}

void report_real_time(const fs::path& rate_group, bool idle_poll) {
  const nlohmann::json rg = read_json(rate_group);
  if (rg.is_discarded() || !rg.contains("period_error_ns")) return;
  const auto late = rg.value("late_commands", 0), overruns = rg.value("overruns", 0);
  exec::log::info("real time ({}): {} ticks, {} late commands, {} overruns; {} ({})", rg.value("scheduling", std::string("?")),
                  rg.value("ticks", 0), late, overruns, period_errors_line(rg), rate_group.string());
  bool late_anywhere = late > 0 || overruns > 0;
  const nlohmann::json nodes = rg.value("nodes", nlohmann::json::object());
  for (const auto& [name, g] : nodes.items()) {
    if (name == core::names::kPlant || !g.contains("period_error_ns")) continue;
    exec::log::info("  {}: {} cycles, {} late inputs, {} held, {} slips; {}", name, g.value("cycles", 0), g.value("late_inputs", 0),
                    g.value("held_commands", 0), g.value("slips", 0), period_errors_line(g));
    late_anywhere = late_anywhere || g.value("late_inputs", 0) > 0 || g.value("slips", 0) > 0;
  }
  if (late_anywhere && !idle_poll) {
    exec::log::info(
        "on a VM most late commands and overruns come from idle vCPUs halting between ticks: "
        "--idle-poll (with --rt-priority N) removes them (docs/dds.md, real time)");
  }
}

}  // namespace tecs::launch
