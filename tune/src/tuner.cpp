#include "lgmd/tune/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "lgmd/tune/cmaes.hpp"

namespace lgmd::tune {

namespace {

// Squared distance of `x` from the unit cube.
double outside(const std::vector<double>& x) {
  double d = 0.0;
  for (const double v : x) {
    const double c = std::clamp(v, 0.0, 1.0);
    d += (v - c) * (v - c);
  }
  return d;
}

}  // namespace

std::vector<double> full_score(const Objective& objective, const Metrics& metrics, double penalty) {
  std::vector<double> s = objective.score(metrics);
  s.push_back(metrics.margin);
  s.push_back(-penalty);
  return s;
}

namespace {

// A refused set's score: full_score's layout with every entry below anything a set that ran can score.
std::vector<double> refused_score(const Objective& objective) {
  std::vector<double> s = full_score(objective, Metrics{}, 0.0);
  std::fill(s.begin(), s.end(), std::numeric_limits<double>::lowest());
  return s;
}

}  // namespace

SearchResult search(const SearchSpace& space, const Objective& objective, const Params& start,
                    const SearchOptions& options, const Evaluator& evaluate) {
  SearchResult result;
  const std::vector<double> start_unit = space.encode(start);
  auto record = [&](const std::vector<std::vector<double>>& points, int generation, int restart) {
    std::vector<Params> sets;
    std::vector<Params> runnable;
    std::vector<bool> refused;
    for (const std::vector<double>& x : points) {
      sets.push_back(space.decode(x));
      refused.push_back(!validate(sets.back()));
      if (!refused.back()) {
        runnable.push_back(sets.back());
      }
    }
    const std::vector<Metrics> metrics = runnable.empty() ? std::vector<Metrics>{} : evaluate(runnable);
    std::vector<std::size_t> indices;
    std::size_t next_run = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      Candidate c;
      c.params = sets[k];
      c.unit = points[k];
      c.refused = refused[k];
      if (c.refused) {
        c.score = refused_score(objective);
      } else {
        c.metrics = metrics[next_run++];
        c.score = full_score(objective, c.metrics, outside(points[k]));
      }
      c.generation = generation;
      c.restart = restart;
      indices.push_back(result.history.size());
      if (result.history.empty() || better(c.score, result.history[result.best].score)) {
        result.best = result.history.size();
      }
      result.history.push_back(std::move(c));
    }
    return indices;
  };
  // The start point first, so the result is never worse than it on these clips.
  record({start_unit}, -1, 0);
  if (space.dims.empty()) {
    return result;
  }
  int lambda = options.lambda;
  std::vector<double> mean = start_unit;
  std::uint64_t seed = options.seed;
  while (static_cast<int>(result.history.size()) < options.budget) {
    Cmaes es(mean, options.sigma0, seed, lambda);
    lambda = es.constants().lambda;
    while (static_cast<int>(result.history.size()) < options.budget) {
      std::vector<std::vector<double>> points = es.ask();
      const std::size_t room = static_cast<std::size_t>(options.budget) - result.history.size();
      const bool last = points.size() > room;
      if (last) {
        points.resize(room);  // the budget ends inside this generation: evaluate what fits, no update
      }
      const std::vector<std::size_t> idx = record(points, es.generation(), result.restarts);
      if (last) {
        break;
      }
      std::vector<std::size_t> order(points.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      // Stable: among equals the earlier sample ranks first, so ties break the same way every run.
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return better(result.history[idx[a]].score, result.history[idx[b]].score);
      });
      es.tell(order);
      if (es.max_std() < 1e-3) {
        break;
      }
    }
    if (static_cast<int>(result.history.size()) >= options.budget) {
      break;
    }
    // IPOP restart from the best point so far, with twice the population and a new seed.
    ++result.restarts;
    lambda *= 2;
    mean = result.history[result.best].unit;
    for (double& v : mean) {
      v = std::clamp(v, 0.0, 1.0);
    }
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  }
  return result;
}

std::vector<SensitivityCurve> sensitivity(const SearchSpace& space, const Params& at, int points,
                                          const Evaluator& evaluate) {
  std::vector<SensitivityCurve> curves;
  for (std::size_t d = 0; d < space.dims.size(); ++d) {
    const Dimension& dim = space.dims[d];
    SensitivityCurve curve;
    curve.dim = d;
    std::vector<double> values;
    const ParamKind kind = param_table()[dim.param].kind;
    if (kind == ParamKind::choice) {
      for (const int c : dim.choices) {
        values.push_back(c);
      }
    } else if (kind == ParamKind::integer && dim.hi - dim.lo + 1 <= points) {
      for (double v = std::ceil(dim.lo); v <= dim.hi; v += 1.0) {
        values.push_back(v);
      }
    } else {
      for (int k = 0; k < points; ++k) {
        const double v = dim.decode(points > 1 ? static_cast<double>(k) / (points - 1) : 0.5);
        if (values.empty() || v != values.back()) {
          values.push_back(v);
        }
      }
    }
    std::vector<Params> sets;
    for (const double v : values) {
      Params p = at;
      (void)set_param(p, dim.param, v);
      if (validate(p)) {
        sets.push_back(p);
        curve.values.push_back(v);
      }
    }
    curve.metrics = evaluate(sets);
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace lgmd::tune
