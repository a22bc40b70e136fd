// Plans and parallel execution of the runs (see sweep.hpp).

#include "sweep.hpp"

#include "walters/control/errors.hpp"
#include "walters/error.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace walters::cli {

std::size_t Plan::runs() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> Plan::position(std::size_t i) const {
  std::vector<std::size_t> pos(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    pos[k] = i % axes[k].values.size();
    i /= axes[k].values.size();
  }
  return pos;
}

std::vector<Override> Plan::overrides(std::size_t i) const {
  auto o = fixed;
  const auto pos = position(i);
  for (std::size_t k = 0; k < axes.size(); ++k) o.push_back({axes[k].key, axes[k].values[pos[k]]});
  return o;
}

std::string Plan::label(std::size_t i, const Case& c) const {
  (void)i;
  std::string s;
  for (const auto& a : axes) s += (s.empty() ? "" : ", ") + a.key + " = " + c.value(a.key).show();
  return s;
}

Plan parse_plan(const std::vector<std::string>& sets) {
  Plan p;
  std::vector<std::string> seen;
  for (const auto& arg : sets) {
    auto [key, values] = split_set(arg);
    if (key.empty()) throw UsageError("--set " + arg + ": expected KEY=VALUE[,VALUE...]");
    for (const auto& v : values)
      if (v.empty()) throw UsageError("--set " + arg + ": empty value");
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw UsageError("--set " + arg + ": key '" + key + "' is set twice; give it once (several values: KEY=V1,V2,...)");
    seen.push_back(key);
    if (values.size() == 1) {
      p.fixed.push_back({key, values[0]});
      continue;
    }
    if (p.axes.size() == 2)
      throw UsageError("--set " + arg + ": at most two --set may list several values (already sweeping " + p.axes[0].key +
                       " and " + p.axes[1].key + ")");
    p.axes.push_back({key, values});
  }
  if (p.axes.size() == 2 && p.axes[0].values.size() * p.axes[1].values.size() > max_runs)
    throw UsageError("--set: the sweep of " + p.axes[0].key + " x " + p.axes[1].key + " has " +
                     std::to_string(p.axes[0].values.size() * p.axes[1].values.size()) + " runs, at most " +
                     std::to_string(max_runs) + " are allowed");
  if (p.axes.size() == 1 && p.axes[0].values.size() > max_runs)
    throw UsageError("--set " + p.axes[0].key + ": " + std::to_string(p.axes[0].values.size()) +
                     " values, at most " + std::to_string(max_runs) + " are allowed");
  return p;
}

void check_plan_values(const std::filesystem::path& file, const Plan& plan) {
  if (plan.axes.empty()) {
    (void)load_case(file, plan.fixed);
    return;
  }
  std::vector<std::string> problems;
  for (const auto& axis : plan.axes)
    for (const auto& v : axis.values) {
      auto o = plan.fixed;
      o.push_back({axis.key, v});
      try {
        (void)load_case(file, o);
      } catch (const CaseError& e) {
        for (const auto& p : e.problems())
          if (std::find(problems.begin(), problems.end(), p) == problems.end()) problems.push_back(p);
      }
      if (problems.size() > 50) break;
    }
  if (!problems.empty()) throw CaseError(problems);
}

namespace {

struct Slot {
  std::optional<Case> c;
  Outcome outcome;
  std::exception_ptr error;
};

Slot compute(const std::filesystem::path& file, const Plan& plan, std::size_t i) {
  Slot s;
  try {
    s.c.emplace(load_case(file, plan.overrides(i)));
    const std::string where = file.string() + (plan.axes.empty() ? "" : " (" + plan.label(i, *s.c) + ")");
    try {
      s.outcome = run_study(*s.c);
    } catch (const walters::domain_error& e) {
      throw CaseError({where + ": the inputs are outside the domain of " + e.equation() + ": " + e.what()});
    } catch (const walters::control::control_error& e) {
      throw NumericalError(where + ": numerical failure: " + e.what());
    } catch (const std::bad_alloc&) {
      throw NumericalError(where + ": out of memory");
    } catch (const CaseError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw NumericalError(where + ": numerical failure: " + e.what());
    }
  } catch (...) {
    s.error = std::current_exception();
  }
  return s;
}

} // namespace

void run_plan(const std::filesystem::path& file, const Plan& plan, unsigned jobs,
              const std::function<void(std::size_t, const Case&, Outcome&)>& consume) {
  const std::size_t n = plan.runs();
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, n));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      Slot s = compute(file, plan, i);
      if (s.error) std::rethrow_exception(s.error);
      consume(i, *s.c, s.outcome);
    }
    return;
  }
  const std::size_t window = 4 * static_cast<std::size_t>(jobs); // runs computed ahead of the writer
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::condition_variable done, space;
  std::map<std::size_t, Slot> ready;
  std::size_t consumed = 0;
  bool stop = false;
  std::vector<std::thread> pool;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      {
        std::unique_lock lock(m);
        space.wait(lock, [&] { return stop || i < consumed + window; });
        if (stop) return;
      }
      Slot s = compute(file, plan, i);
      {
        const std::lock_guard lock(m);
        ready.emplace(i, std::move(s));
      }
      done.notify_all();
    }
  };
  auto halt = [&] {
    {
      const std::lock_guard lock(m);
      stop = true;
    }
    space.notify_all();
    for (auto& t : pool) t.join();
    pool.clear();
  };
  for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(worker);
  try {
    for (std::size_t i = 0; i < n; ++i) {
      Slot s;
      {
        std::unique_lock lock(m);
        done.wait(lock, [&] { return ready.count(i) > 0; });
        s = std::move(ready.at(i));
        ready.erase(i);
        consumed = i + 1;
      }
      space.notify_all();
      if (s.error) std::rethrow_exception(s.error);
      consume(i, *s.c, s.outcome);
    }
  } catch (...) {
    halt();
    throw;
  }
  halt();
}

} // namespace walters::cli
