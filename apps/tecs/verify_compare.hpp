#pragma once
// The comparison `tecs verify` makes, field by field and tick by tick, between what a recording
// holds and what the node under test answers: bit for bit by default; --tolerance X (absolute,
// every field), --tolerance FIELD=X (one field, by its path or the path without its index:
// reel_rate_m_per_s covers reel_rate_m_per_s[0..]), --relative R (|difference| <= R * |recorded|
// passes too). It keeps the first divergences (tick, topic, field, both values), the largest
// difference of every field, and writes the report (stdout and --report JSON).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tecs::apps {

struct Tolerances {
  double absolute = 0.0;                    //!< every field
  std::map<std::string, double> per_field;  //!< by path, or path without [index]
  double relative = 0.0;                    //!< of |recorded|
  //! Parses --tolerance values (X or FIELD=X); throws std::invalid_argument naming the bad one.
  static Tolerances parse(const std::vector<std::string>& tolerance, double relative);
  bool exact() const { return absolute == 0.0 && per_field.empty() && relative == 0.0; }
  std::string describe() const;
};

class Comparison {
 public:
  Comparison(std::string topic, Tolerances tolerances, int show) : topic_(std::move(topic)), tol_(std::move(tolerances)), show_(show) {}

  //! One field of one tick; absent values (nullopt) are a divergence.
  void check(std::int64_t tick, std::int64_t time_ns, const std::string& field, std::optional<double> recorded, std::optional<double> ours);
  //! Closes the tick's checks: counts it compared, and diverging if any field did.
  void end_tick(std::int64_t tick);

  std::int64_t compared() const { return compared_; }
  std::int64_t diverging() const { return diverging_; }
  bool agree() const { return compared_ > 0 && diverging_ == 0; }

  //! The report: divergences shown ("WHO gives"), the summary, the largest differences; `notes`
  //! after the summary.
  void print(const std::string& what, const std::string& who, const std::string& notes) const;
  nlohmann::json json() const;

 private:
  struct Divergence {
    std::int64_t tick, time_ns;
    std::string field;
    std::optional<double> recorded, ours;
  };
  bool agrees(const std::string& field, double recorded, double ours) const;

  std::string topic_;
  Tolerances tol_;
  int show_;
  std::vector<Divergence> shown_;
  std::vector<Divergence> this_tick_;
  std::int64_t compared_ = 0, diverging_ = 0;
  std::optional<std::int64_t> first_tick_, last_tick_;
  std::map<std::string, std::pair<double, std::int64_t>> largest_;  // field -> (|difference|, tick)
};

//! "%.17g": every double printed so that it reads back bit for bit.
std::string number(double v);

}  // namespace tecs::apps
