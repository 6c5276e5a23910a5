// Splitting labelled clips into training and test sets: by clip, stratified by label, seeded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lgmd::tune {

/// One train/test partition of clip indices (both sorted ascending, disjoint, together all clips).
struct Split {
  std::vector<std::size_t> train;
  std::vector<std::size_t> test;
};

/// Stratified k-fold: the clips of each label are shuffled (seeded) and dealt round-robin to the folds, so
/// every fold's test set has floor or ceil of count/k clips of each label; fold i's test set is the i-th
/// share, its training set the rest. k = labels.size() is leave-one-out. Throws std::invalid_argument
/// unless 2 <= k <= labels.size().
std::vector<Split> stratified_kfold(std::span<const bool> labels, int k, std::uint64_t seed);

/// One stratified held-out split: round(fraction * count) clips of each label go to the test set (at
/// least one of each label that has two or more clips, never all of a label). Throws
/// std::invalid_argument unless 0 < fraction < 1.
Split stratified_holdout(std::span<const bool> labels, double fraction, std::uint64_t seed);

/// Warnings about what `splits` can tell: a test set with fewer than `min_per_class` clips of a label
/// (too few to estimate a rate), or a training set without any clip of a label. Empty when all is well.
std::vector<std::string> split_warnings(std::span<const bool> labels, std::span<const Split> splits,
                                        int min_per_class = 10);

}  // namespace lgmd::tune
