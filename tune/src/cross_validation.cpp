#include "lgmd/tune/cross_validation.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace lgmd::tune {

namespace {

Evaluator evaluator_on(const std::vector<CachedClip>& clips, const std::vector<std::size_t>& subset, unsigned jobs) {
  return [&clips, subset, jobs](std::span<const Params> sets) {
    const auto outcomes = run_population(clips, subset, sets, jobs);
    std::vector<Metrics> out;
    for (const auto& o : outcomes) {
      out.push_back(metrics_of(o));
    }
    return out;
  };
}

std::vector<ClipOutcome> outcomes_on(const std::vector<CachedClip>& clips, const std::vector<std::size_t>& subset,
                                     const Params& params, unsigned jobs) {
  const Params sets[] = {params};
  return run_population(clips, subset, sets, jobs)[0];
}

}  // namespace

TuneResult run_tune(const std::vector<CachedClip>& all, const TuneConfig& config) {
  TuneResult r;
  std::vector<CachedClip> clips;
  for (const CachedClip& c : all) {
    if (c.error.empty()) {
      clips.push_back(c);
    } else {
      r.skipped.push_back(c.clip.name + ": " + c.error);
    }
  }
  for (const CachedClip& c : clips) {
    r.clips.push_back(c.clip);
  }
  if (clips.empty()) {
    throw std::invalid_argument("no readable clip to tune on");
  }
  auto say = [&](const std::string& line) {
    if (config.progress) {
      config.progress(line);
    }
  };
  std::vector<bool> labels_vec;
  for (const CachedClip& c : clips) {
    labels_vec.push_back(c.clip.collision);
  }
  // std::vector<bool> has no contiguous storage; copy into a plain array for the span.
  std::unique_ptr<bool[]> labels(new bool[labels_vec.size()]);
  std::copy(labels_vec.begin(), labels_vec.end(), labels.get());
  const std::span<const bool> label_span(labels.get(), labels_vec.size());
  const int positives = static_cast<int>(std::count(labels_vec.begin(), labels_vec.end(), true));
  const int negatives = static_cast<int>(clips.size()) - positives;
  if (positives == 0 || negatives == 0) {
    r.warnings.push_back(std::string("every clip is ") + (positives == 0 ? "without" : "with") +
                         " a collision: the objective can only trade one rate, not separate the classes");
  }

  std::vector<Split> splits;
  const int n = static_cast<int>(clips.size());
  if (config.holdout > 0.0) {
    splits.push_back(stratified_holdout(label_span, config.holdout, config.search.seed));
    r.scheme = "held-out " + std::to_string(static_cast<int>(config.holdout * 100.0 + 0.5)) + "%";
  } else if (config.folds >= 2) {
    if (config.folds > n) {
      throw std::invalid_argument("--folds " + std::to_string(config.folds) + " is more than the " + std::to_string(n) +
                                  " usable clips");
    }
    splits = stratified_kfold(label_span, config.folds, config.search.seed);
    r.scheme = config.folds == n ? "leave-one-out" : std::to_string(config.folds) + "-fold";
  } else {
    r.scheme = "none";
    r.warnings.push_back(
        "no train/test split (--folds 0): the metrics below are training metrics and overstate "
        "how well the parameters generalise");
  }
  const std::vector<std::string> split_warns = split_warnings(label_span, splits);
  r.warnings.insert(r.warnings.end(), split_warns.begin(), split_warns.end());

  std::vector<ClipOutcome> pooled_best, pooled_base;
  for (std::size_t f = 0; f < splits.size(); ++f) {
    FoldResult fold;
    fold.split = splits[f];
    say("fold " + std::to_string(f + 1) + "/" + std::to_string(splits.size()) + ": searching on " +
        std::to_string(fold.split.train.size()) + " clips");
    SearchOptions opts = config.search;
    opts.seed = config.search.seed + 1000003ULL * (f + 1);
    fold.search = search(config.space, config.objective, config.baseline, opts,
                         evaluator_on(clips, fold.split.train, config.jobs));
    const Params& best = fold.search.history[fold.search.best].params;
    fold.train_best = fold.search.history[fold.search.best].metrics;
    fold.train_baseline = metrics_of(outcomes_on(clips, fold.split.train, config.baseline, config.jobs));
    fold.test_best_outcomes = outcomes_on(clips, fold.split.test, best, config.jobs);
    fold.test_baseline_outcomes = outcomes_on(clips, fold.split.test, config.baseline, config.jobs);
    fold.test_best = metrics_of(fold.test_best_outcomes);
    fold.test_baseline = metrics_of(fold.test_baseline_outcomes);
    pooled_best.insert(pooled_best.end(), fold.test_best_outcomes.begin(), fold.test_best_outcomes.end());
    pooled_base.insert(pooled_base.end(), fold.test_baseline_outcomes.begin(), fold.test_baseline_outcomes.end());
    r.folds.push_back(std::move(fold));
  }
  r.pooled_test_best = metrics_of(pooled_best);
  r.pooled_test_baseline = metrics_of(pooled_base);
  r.pooled_test_best_outcomes = std::move(pooled_best);
  r.pooled_test_baseline_outcomes = std::move(pooled_base);

  if (config.holdout > 0.0) {
    r.final_train = splits[0].train;
    r.final_search = r.folds[0].search;
  } else {
    for (std::size_t i = 0; i < clips.size(); ++i) {
      r.final_train.push_back(i);
    }
    say("final search on all " + std::to_string(clips.size()) + " clips");
    r.final_search = search(config.space, config.objective, config.baseline, config.search,
                            evaluator_on(clips, r.final_train, config.jobs));
  }
  r.best = r.final_search.history[r.final_search.best].params;
  r.final_train_best = r.final_search.history[r.final_search.best].metrics;
  r.final_train_baseline = metrics_of(outcomes_on(clips, r.final_train, config.baseline, config.jobs));
  if (config.sensitivity_points > 0) {
    say("sensitivity sweeps");
    r.sensitivity =
        sensitivity(config.space, r.best, config.sensitivity_points, evaluator_on(clips, r.final_train, config.jobs));
  }
  return r;
}

}  // namespace lgmd::tune
