#include "fit/evaluator.hpp"

#include <atomic>
#include <exception>
#include <thread>

namespace hallux::fit_toe {

Evaluator::Evaluator(SimulationSetup setup, grf::Profile human, ResidualOptions options, int jobs)
    : setup_(std::move(setup)), human_(std::move(human)), options_(options) {
  jobs_ = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<Evaluated> Evaluator::evaluate(const std::vector<ToeSpring>& springs) {
  std::vector<std::pair<double, double>> todo;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const ToeSpring& s : springs) {
      const auto key = std::make_pair(s.stiffness, s.damping);
      bool queued = false;
      for (const auto& t : todo) queued |= t == key;
      if (!cache_.count(key) && !queued) todo.push_back(key);
    }
  }
  // A pool of `jobs_` threads taking the next spring from a shared counter.
  std::vector<Evaluated> done(todo.size());
  std::vector<std::exception_ptr> errors(todo.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < todo.size();) {
      try {
        Evaluated& e = done[i];
        e.sim = simulate(setup_, ToeSpring{todo[i].first, todo[i].second});
        e.r = residuals(e.sim, human_, options_);
        e.cost = cost_of(e.r);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t n_threads = std::min<std::size_t>(static_cast<std::size_t>(jobs_), todo.size());
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(work);
  if (!todo.empty()) work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    ++stats_.simulations;
    ++total_;
    stats_.falls += done[i].sim.walked ? 0 : 1;
    stats_.wall_s += done[i].sim.wall_s;
    cache_[todo[i]] = std::move(done[i]);
  }
  std::vector<Evaluated> out;
  for (const ToeSpring& s : springs) out.push_back(cache_.at({s.stiffness, s.damping}));
  return out;
}

Evaluator::Stats Evaluator::take_stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats s = stats_;
  stats_ = Stats{};
  return s;
}

}  // namespace hallux::fit_toe
