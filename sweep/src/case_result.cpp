#include "tecs/sweep/case_result.hpp"

#include <stdexcept>
#include <variant>

namespace tecs::sweep {

namespace {
using OptionalField = std::optional<double> CaseResult::*;
using CountField = std::int64_t CaseResult::*;
using PlainField = double CaseResult::*;
using FlagField = bool CaseResult::*;
struct Field {
  const char* name;
  std::variant<OptionalField, CountField, PlainField, FlagField> member;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"crawl_start_s", &CaseResult::crawl_start_s},
      {"crawl_end_s", &CaseResult::crawl_end_s},
      {"crawl_time_s", &CaseResult::crawl_time_s},
      {"crawl_ended", &CaseResult::crawl_ended},
      {"final_distance_m", &CaseResult::final_distance_m},
      {"final_distance_error_m", &CaseResult::final_distance_error_m},
      {"final_g_level_error", &CaseResult::final_g_level_error},
      {"peak_crawl_speed_m_per_s", &CaseResult::peak_crawl_speed_m_per_s},
      {"station_peak_front_g", &CaseResult::station_peak_front_g},
      {"station_peak_side_g", &CaseResult::station_peak_side_g},
      {"station_peak_long_g", &CaseResult::station_peak_long_g},
      {"station_peak_g", &CaseResult::station_peak_g},
      {"reel_rate_limited_ticks", &CaseResult::reel_rate_limited_ticks},
      {"reel_acceleration_limited_ticks", &CaseResult::reel_acceleration_limited_ticks},
      {"crawler_rate_limited_ticks", &CaseResult::crawler_rate_limited_ticks},
      {"crawler_acceleration_limited_ticks", &CaseResult::crawler_acceleration_limited_ticks},
      {"sim_time_s", &CaseResult::sim_time_s},
      {"wall_time_s", &CaseResult::wall_time_s},
  };
  return f;
}

const Field& field(const std::string& name) {
  for (const Field& f : fields()) {
    if (name == f.name) return f;
  }
  throw std::invalid_argument("no result column " + name);
}
}  // namespace

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Field& f : fields()) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::string result_cell(const CaseResult& r, const std::string& name) {
  const Field& f = field(name);
  if (const auto* o = std::get_if<OptionalField>(&f.member)) return (r.**o) ? number_text(*(r.**o)) : "";
  if (const auto* c = std::get_if<CountField>(&f.member)) return std::to_string(r.**c);
  if (const auto* b = std::get_if<FlagField>(&f.member)) return r.**b ? "true" : "false";
  return number_text(r.*std::get<PlainField>(f.member));
}

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["index"] = r.index;
  nlohmann::json inputs = nlohmann::json::array();
  for (const Setting& s : r.settings) inputs.push_back({{"key", s.key}, {"value", s.value}});
  j["inputs"] = inputs;
  j["status"] = r.status;
  for (const Field& f : fields()) {
    if (const auto* o = std::get_if<OptionalField>(&f.member)) {
      j[f.name] = (r.**o) ? nlohmann::json(*(r.**o)) : nlohmann::json(nullptr);
    } else if (const auto* c = std::get_if<CountField>(&f.member)) {
      j[f.name] = r.**c;
    } else if (const auto* b = std::get_if<FlagField>(&f.member)) {
      j[f.name] = r.**b;
    } else {
      j[f.name] = r.*std::get<PlainField>(f.member);
    }
  }
  return j;
}

CaseResult case_result_from_json(const nlohmann::json& j, const std::string& source) {
  CaseResult r;
  std::string at = "index";
  try {
    r.index = j.at("index").get<std::size_t>();
    at = "inputs";
    for (const auto& s : j.at("inputs")) r.settings.push_back({s.at("key").get<std::string>(), s.at("value").get<std::string>()});
    at = "status";
    r.status = j.at("status").get<std::string>();
    for (const Field& f : fields()) {
      at = f.name;
      const nlohmann::json& v = j.at(f.name);
      if (const auto* o = std::get_if<OptionalField>(&f.member)) {
        if (!v.is_null()) r.** o = v.get<double>();
      } else if (const auto* c = std::get_if<CountField>(&f.member)) {
        r.** c = v.get<std::int64_t>();
      } else if (const auto* b = std::get_if<FlagField>(&f.member)) {
        r.** b = v.get<bool>();
      } else {
        r.*std::get<PlainField>(f.member) = v.get<double>();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": " + at + ": " + e.what());
  }
  return r;
}

}  // namespace tecs::sweep
