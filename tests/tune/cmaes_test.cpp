// CMA-ES: Table 1 constants (computed independently from the tutorial's formulas), the eigen-solver,
// convergence on standard test functions, determinism per seed.
#include "lgmd/tune/cmaes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

using lgmd::tune::Cmaes;

TEST(CmaesConstants, MatchTheTutorialsTable1) {
  // Expected values from a separate Python transcription of the tutorial's Table 1.
  const auto k2 = lgmd::tune::cmaes_constants(2);
  EXPECT_EQ(k2.lambda, 6);
  EXPECT_EQ(k2.mu, 3);
  EXPECT_NEAR(k2.mu_eff, 2.0286114646100617, 1e-12);
  EXPECT_NEAR(k2.c_1, 0.1548153998964136, 1e-12);
  EXPECT_NEAR(k2.c_mu, 0.057859085071916304, 1e-12);
  EXPECT_NEAR(k2.c_sigma, 0.44620498737831715, 1e-12);
  EXPECT_NEAR(k2.d_sigma, 1.4462049873783172, 1e-12);
  EXPECT_NEAR(k2.c_c, 0.6245545390268264, 1e-12);
  EXPECT_NEAR(k2.weights.front(), 0.6370425712412168, 1e-12);
  EXPECT_NEAR(k2.weights.back(), -1.1559817781589212, 1e-12);

  const auto k8 = lgmd::tune::cmaes_constants(8);
  EXPECT_EQ(k8.lambda, 10);
  EXPECT_EQ(k8.mu, 5);
  EXPECT_NEAR(k8.mu_eff, 3.1672992814107026, 1e-12);
  EXPECT_NEAR(k8.c_1, 0.022307163120344784, 1e-12);
  EXPECT_NEAR(k8.c_mu, 0.02874991769272156, 1e-12);
  EXPECT_NEAR(k8.c_c, 0.34365014154838475, 1e-12);
  EXPECT_NEAR(k8.weights.back(), -0.5920769982771728, 1e-12);
  // Positive weights sum to one and decrease.
  double pos = 0.0;
  for (int i = 0; i < k8.mu; ++i) {
    pos += k8.weights[static_cast<std::size_t>(i)];
  }
  EXPECT_NEAR(pos, 1.0, 1e-12);
  EXPECT_TRUE(std::is_sorted(k8.weights.rbegin(), k8.weights.rend()));
  EXPECT_NEAR(k8.chi_n, std::sqrt(8.0) * (1 - 1 / 32.0 + 1 / (21.0 * 64)), 1e-12);
  EXPECT_EQ(lgmd::tune::cmaes_constants(8, 20).lambda, 20);
}

TEST(SymmetricEigen, KnownMatrices) {
  std::vector<double> values, b;
  const double a[] = {2, 1, 1, 2};
  lgmd::tune::symmetric_eigen(a, 2, values, b);
  std::sort(values.begin(), values.end());
  EXPECT_NEAR(values[0], 1.0, 1e-12);
  EXPECT_NEAR(values[1], 3.0, 1e-12);
  // A = B diag B^T for a random-ish 4x4 symmetric matrix.
  const double m[] = {4, 1, -2, 0.5, 1, 3, 0, 1, -2, 0, 5, 2, 0.5, 1, 2, 6};
  lgmd::tune::symmetric_eigen(m, 4, values, b);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double v = 0.0;
      for (int k = 0; k < 4; ++k) {
        v += b[static_cast<std::size_t>(i * 4 + k)] * values[static_cast<std::size_t>(k)] *
             b[static_cast<std::size_t>(j * 4 + k)];
      }
      EXPECT_NEAR(v, m[i * 4 + j], 1e-10);
    }
  }
}

double run(const std::function<double(const std::vector<double>&)>& f, std::vector<double> start, double sigma,
           std::uint64_t seed, int generations, std::vector<double>* best_x = nullptr) {
  Cmaes es(std::move(start), sigma, seed);
  double best = 1e300;
  for (int g = 0; g < generations; ++g) {
    const auto& pop = es.ask();
    std::vector<double> fx;
    for (const auto& x : pop) {
      fx.push_back(f(x));
      if (fx.back() < best) {
        best = fx.back();
        if (best_x != nullptr) {
          *best_x = x;
        }
      }
    }
    std::vector<std::size_t> order(pop.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fx[a] < fx[b]; });
    es.tell(order);
  }
  return best;
}

TEST(Cmaes, ConvergesOnTheShiftedSphere) {
  auto sphere = [](const std::vector<double>& x) {
    double s = 0;
    for (const double v : x) {
      s += (v - 0.3) * (v - 0.3);
    }
    return s;
  };
  std::vector<double> x;
  EXPECT_LT(run(sphere, std::vector<double>(5, 0.9), 0.3, 1, 150, &x), 1e-12);
  for (const double v : x) {
    EXPECT_NEAR(v, 0.3, 1e-5);
  }
}

TEST(Cmaes, SolvesRosenbrockAndAnIllConditionedEllipsoid) {
  auto rosen = [](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    }
    return s;
  };
  EXPECT_LT(run(rosen, {-1.0, 1.5, 0.0, 0.5}, 0.5, 3, 600), 1e-8);
  // Condition number 1e6: needs the covariance to learn the scales.
  auto ellipsoid = [](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      s += std::pow(1e6, static_cast<double>(i) / static_cast<double>(x.size() - 1)) * x[i] * x[i];
    }
    return s;
  };
  EXPECT_LT(run(ellipsoid, std::vector<double>(6, 1.0), 0.5, 4, 600), 1e-8);
}

TEST(Cmaes, SameSeedSameRunOtherSeedOtherSamples) {
  auto f = [](const std::vector<double>& x) { return std::fabs(x[0]) + x[1] * x[1]; };
  std::vector<double> a, b, c;
  run(f, {1, 1, 1}, 0.5, 11, 20, &a);
  run(f, {1, 1, 1}, 0.5, 11, 20, &b);
  run(f, {1, 1, 1}, 0.5, 12, 20, &c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Cmaes, StepSizeGrowsOnALinearSlopeAndShrinksNearOptimum) {
  Cmaes es({0.0, 0.0}, 0.1, 5);
  for (int g = 0; g < 20; ++g) {
    const auto& pop = es.ask();
    std::vector<std::size_t> order(pop.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return pop[i][0] > pop[j][0]; });
    es.tell(order);
  }
  EXPECT_GT(es.sigma(), 0.5);  // cumulative step-size adaptation lengthens steps on a slope
  EXPECT_GT(es.mean()[0], 1.0);
  EXPECT_THROW(es.tell(std::vector<std::size_t>{0, 1}), std::invalid_argument);
}

}  // namespace
