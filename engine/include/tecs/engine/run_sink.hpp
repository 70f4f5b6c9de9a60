#pragma once
// Where a run's rows and its summary go: the output folder (timeseries.csv, summary.json) for
// tecs sim, run and the plant node; memory for a sweep's case.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tecs/core/run_result.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/plant/plant.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::engine {

class RunSink {
 public:
  virtual ~RunSink() = default;
  //! One row: the plant at tick 0, at every output interval, and at the end.
  virtual void row(const plant::Plant& plant) = 0;
  //! The run is over: result and the wall time of its ticks [s].
  virtual void finish(const plant::Plant& plant, double wall_s, const core::RunResult& result) = 0;
  //! One key more in the run's summary (`handovers`), written by finish; the last value counts.
  virtual void add_to_summary(const std::string& key, const nlohmann::json& value) {
    (void)key;
    (void)value;
  }
};

//! The output folder (plant::RunOutput): every row flushed as written, summary.json at the end.
class FolderSink final : public RunSink {
 public:
  //! Creates the folder and its timeseries.csv; throws naming the path on failure.
  FolderSink(const std::filesystem::path& dir, const core::Scenario& scenario) : output_(dir, scenario) {}
  void row(const plant::Plant& plant) override { output_.write(plant.measure()); }
  void finish(const plant::Plant& plant, double wall_s, const core::RunResult& result) override {
    output_.finish(plant.measure(), plant.integrator().stats(), plant.initial_equilibrium(), wall_s, result.text(), &extra_);
  }
  void add_to_summary(const std::string& key, const nlohmann::json& value) override { extra_[key] = value; }
  const std::filesystem::path& dir() const { return output_.dir(); }
  const std::optional<std::string>& write_error() const { return output_.write_error(); }

 private:
  plant::RunOutput output_;
  nlohmann::json extra_ = nlohmann::json::object();
};

}  // namespace tecs::engine
