#include "tecs/sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "tecs/sweep/case_run.hpp"

namespace tecs::sweep {

std::string case_header(const SweepFile& sweep, const SweepCase& c) {
  std::string h = "Case " + std::to_string(c.index) + " of sweep " + sweep.name + " (" + sweep.path + "), on " + sweep.base_scenario + ":";
  for (const Setting& s : c.settings) h += "\n  " + s.key + ": " + s.value;
  return h;
}

namespace {
CaseResult run_one(const SweepFile& sweep, const SweepCase& c, const BaseScenario& base, const SweepFolder& folder) {
  const std::string source = folder.case_scenario_path(c.index).string();
  try {
    const std::string yaml = base.case_yaml(c.settings, case_header(sweep, c));
    folder.write_case_scenario(c.index, yaml);
    return run_case(BaseScenario::read_case(yaml, source), c.index, c.settings);
  } catch (const SettingError& e) {
    CaseResult r;
    r.index = c.index;
    r.settings = c.settings;
    r.status = std::string("refused: ") + e.what();
    return r;
  }
}
}  // namespace

SweepProgress run_sweep(const SweepFile& sweep, const std::vector<SweepCase>& cases, const BaseScenario& base, const SweepFolder& folder,
                        const SweepRunOptions& opt) {
  const std::size_t end = std::min(opt.end, cases.size());
  std::vector<const SweepCase*> to_run;
  SweepProgress progress;
  for (std::size_t i = opt.first; i < end; ++i) {
    ++progress.total;
    if (folder.finished(cases[i])) {
      ++progress.already_done;
    } else {
      to_run.push_back(&cases[i]);
    }
  }
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;  // the first that cannot be a case's row (a folder not writable): stops all
  std::atomic<bool> failed{false};
  auto worker = [&] {
    while (!failed) {
      if (opt.stop_requested && opt.stop_requested()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= to_run.size()) return;
      try {
        const CaseResult r = run_one(sweep, *to_run[k], base, folder);
        folder.write_result(r);
        const std::lock_guard lock(mutex);
        ++progress.ran;
        if (!r.completed()) ++progress.not_completed;
        progress.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (opt.on_case) opt.on_case(progress, r);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  const unsigned threads = std::max(1u, std::min<unsigned>(opt.jobs, static_cast<unsigned>(std::max<std::size_t>(to_run.size(), 1))));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  progress.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return progress;
}

}  // namespace tecs::sweep
