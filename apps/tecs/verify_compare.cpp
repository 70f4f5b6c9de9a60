#include "verify_compare.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace tecs::apps {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Tolerances Tolerances::parse(const std::vector<std::string>& tolerance, double relative) {
  Tolerances t;
  t.relative = relative;
  for (const auto& item : tolerance) {
    const auto eq = item.find('=');
    const std::string value = eq == std::string::npos ? item : item.substr(eq + 1);
    double x = -1.0;
    try {
      std::size_t used = 0;
      x = std::stod(value, &used);
      if (used != value.size()) x = -1.0;
    } catch (const std::exception&) {
    }
    if (!(x >= 0.0) || !std::isfinite(x)) throw std::invalid_argument("--tolerance " + item + ": expected X or FIELD=X with X >= 0");
    if (eq == std::string::npos)
      t.absolute = x;
    else
      t.per_field[item.substr(0, eq)] = x;
  }
  return t;
}

std::string Tolerances::describe() const {
  if (exact()) return "exact, bit for bit";
  std::string d;
  if (absolute > 0.0) d += "tolerance " + number(absolute);
  for (const auto& [f, x] : per_field) d += std::string(d.empty() ? "" : ", ") + f + " within " + number(x);
  if (relative > 0.0) d += std::string(d.empty() ? "" : ", ") + "relative " + number(relative);
  return d;
}

bool Comparison::agrees(const std::string& field, double recorded, double ours) const {
  if (std::bit_cast<std::uint64_t>(recorded) == std::bit_cast<std::uint64_t>(ours)) return true;
  double allowed = tol_.absolute;
  auto it = tol_.per_field.find(field);
  if (it == tol_.per_field.end()) it = tol_.per_field.find(field.substr(0, field.find('[')));
  if (it != tol_.per_field.end()) allowed = it->second;
  const double d = std::abs(recorded - ours);
  return d <= allowed || d <= tol_.relative * std::abs(recorded);
}

void Comparison::check(std::int64_t tick, std::int64_t time_ns, const std::string& field, std::optional<double> recorded,
                       std::optional<double> ours) {
  if (recorded && ours) {
    const double d = std::abs(*recorded - *ours);
    auto [l, first] = largest_.try_emplace(field, d, tick);  // the first compared tick, not tick 0
    if (!first && (d > l->second.first || (std::isnan(d) && !std::isnan(l->second.first)))) l->second = {d, tick};
    if (agrees(field, *recorded, *ours)) return;
  }
  this_tick_.push_back({tick, time_ns, field, recorded, ours});
}

void Comparison::end_tick(std::int64_t tick) {
  ++compared_;
  if (!first_tick_) first_tick_ = tick;
  last_tick_ = tick;
  if (!this_tick_.empty()) {
    ++diverging_;
    for (auto& d : this_tick_) {
      if (static_cast<int>(shown_.size()) < show_) shown_.push_back(d);
    }
  }
  this_tick_.clear();
}

void Comparison::print(const std::string& what, const std::string& who, const std::string& notes) const {
  auto value_text = [](const std::optional<double>& v) { return v ? number(*v) : std::string("(none)"); };
  std::cout << "tecs verify: " << what << " (" << tol_.describe() << ")\n";
  for (const auto& d : shown_) {
    std::cout << "divergence: tick " << d.tick << " (t = " << number(static_cast<double>(d.time_ns) * 1e-9) << " s), " << topic_ << " "
              << d.field << ": recorded " << value_text(d.recorded) << ", " << who << " gives " << value_text(d.ours);
    if (d.recorded && d.ours) std::cout << " (difference " << number(*d.ours - *d.recorded) << ")";
    std::cout << "\n";
  }
  std::cout << "summary: " << compared_ << " ticks compared";
  if (first_tick_) std::cout << " (" << *first_tick_ << ".." << *last_tick_ << ")";
  std::cout << ", " << (compared_ - diverging_) << " agree, " << diverging_ << " diverge" << notes << "\n";
  for (const auto& [field, l] : largest_) {
    std::cout << "  largest |difference| " << field << ": " << number(l.first)
              << (l.first == 0.0 ? std::string(" (none on any tick)") : " at tick " + std::to_string(l.second)) << "\n";
  }
}

nlohmann::json Comparison::json() const {
  nlohmann::json j;
  j["topic"] = topic_;
  j["tolerance"] = tol_.absolute;
  if (!tol_.per_field.empty()) j["field_tolerances"] = tol_.per_field;
  if (tol_.relative > 0.0) j["relative_tolerance"] = tol_.relative;
  j["ticks_compared"] = compared_;
  j["ticks_diverging"] = diverging_;
  if (first_tick_) j["first_tick"] = *first_tick_;
  if (last_tick_) j["last_tick"] = *last_tick_;
  if (!shown_.empty()) {
    const auto& d = shown_.front();
    j["first_divergence"] = {{"tick", d.tick}, {"time_ns", d.time_ns}, {"topic", topic_}, {"field", d.field}};
    if (d.recorded) j["first_divergence"]["recorded"] = *d.recorded;
    if (d.ours) j["first_divergence"]["replayed"] = *d.ours;
  }
  for (const auto& [field, l] : largest_) j["largest_difference"][field] = {{"abs", l.first}, {"tick", l.second}};
  return j;
}

}  // namespace tecs::apps
