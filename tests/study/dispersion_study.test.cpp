// A dispersion study's draws against the distributions' moments (to four standard errors of
// 20 000 draws), its correlations against those given, its statistics against exact values, and
// its runs against themselves: run k the same replayed alone and on one or two threads.

#include <post/planet/presets.hpp>
#include <post/study/dispersion_study.hpp>
#include <post/study/monte_carlo.hpp>
#include <post/study/statistics.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr int kDraws = 20000;

/// The draws of input `j` over runs 0 to kDraws - 1.
std::vector<double> column(const post::DispersionStudy& study, std::size_t j) {
  std::vector<double> values;
  for (int k = 0; k < kDraws; ++k)
    values.push_back(study.draw(static_cast<std::uint64_t>(k))[j]);
  return values;
}

double phi(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}

}  // namespace

TEST_CASE("each distribution's draws have its mean and deviation") {
  const post::DispersionStudy study(11, {{"normal", post::Normal{3.0, 2.0}},
                                         {"uniform", post::Uniform{-1.0, 5.0}},
                                         {"truncated", post::TruncatedNormal{0.0, 1.0, -1.0, 2.0}},
                                         {"table", post::TabulatedDistribution{{0.0, 1.0, 3.0}, {0.0, 0.5, 1.0}}}});
  const double n = kDraws;
  const auto normal = post::summarize(column(study, 0), "normal");
  CHECK(std::abs(normal.mean - 3.0) < 4.0 * 2.0 / std::sqrt(n));
  CHECK(std::abs(normal.deviation - 2.0) < 4.0 * 2.0 / std::sqrt(2.0 * n));
  const auto uniform = post::summarize(column(study, 1), "uniform");
  CHECK(std::abs(uniform.mean - 2.0) < 4.0 * std::sqrt(3.0 / n));
  CHECK(std::abs(uniform.deviation - std::sqrt(3.0)) < 0.03);
  CHECK(uniform.minimum >= -1.0);
  CHECK(uniform.maximum <= 5.0);
  // The truncated normal's mean (phi(a) - phi(b)) / (Phi(b) - Phi(a)).
  const auto truncated = post::summarize(column(study, 2), "truncated");
  const double mass = post::standard_normal_cdf(2.0) - post::standard_normal_cdf(-1.0);
  CHECK(std::abs(truncated.mean - (phi(-1.0) - phi(2.0)) / mass) < 4.0 / std::sqrt(n));
  CHECK(truncated.minimum >= -1.0);
  CHECK(truncated.maximum <= 2.0);
  // The table: half the probability on [0, 1], half on [1, 3], uniform within each.
  const auto table = post::summarize(column(study, 3), "table");
  CHECK(std::abs(table.mean - 1.25) < 4.0 * 0.9 / std::sqrt(n));
  CHECK(std::abs(table.percentiles[1] - 1.0) < 0.03);
}

TEST_CASE("correlated inputs have the correlation given, and the quantiles invert the distribution function") {
  Eigen::MatrixXd c(2, 2);
  c << 1.0, 0.8, 0.8, 1.0;
  const post::DispersionStudy study(5, {{"a", post::Normal{0.0, 1.0}}, {"b", post::Normal{10.0, 3.0}}}, c);
  const auto a = column(study, 0), b = column(study, 1);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    sab += a[k] * (b[k] - 10.0);
    saa += a[k] * a[k];
    sbb += (b[k] - 10.0) * (b[k] - 10.0);
  }
  const double r = sab / std::sqrt(saa * sbb);
  CHECK(std::abs(r - 0.8) < 4.0 * (1.0 - 0.64) / std::sqrt(static_cast<double>(kDraws)));
  for (const double p : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999})
    CHECK(post::standard_normal_cdf(post::standard_normal_quantile(p)) == doctest::Approx(p).epsilon(1e-12));
}

TEST_CASE("the summary's statistics are exact for the values 1 to 100") {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i)
    values.push_back(i);
  const auto s = post::summarize(values, "ramp");
  CHECK(s.count == 100);
  CHECK(s.mean == doctest::Approx(50.5).epsilon(1e-15));
  CHECK(s.deviation == doctest::Approx(std::sqrt(100.0 * 101.0 / 12.0)).epsilon(1e-14));
  CHECK(s.minimum == 1.0);
  CHECK(s.maximum == 100.0);
  CHECK(s.percentiles[0] == doctest::Approx(1.99).epsilon(1e-14));
  CHECK(s.percentiles[1] == doctest::Approx(50.5).epsilon(1e-14));
  CHECK(s.percentiles[2] == doctest::Approx(99.01).epsilon(1e-14));
  CHECK(s.percentiles[3] == doctest::Approx(99.8713).epsilon(1e-13));
  CHECK(post::fraction_meeting(values, [](double v) { return v > 90.0; }) == doctest::Approx(0.1));
}

TEST_CASE("a run draws the same replayed alone, and a study flies the same on one thread and two") {
  const post::DispersionStudy study(2026, {{"speed", post::Normal{200.0, 5.0}}, {"angle", post::Uniform{0.6, 0.9}}});
  CHECK(study.draw(417) == study.draw(417));
  CHECK(study.draw(417) != study.draw(418));
  CHECK(post::DispersionStudy(2027, study.inputs()).draw(417) != study.draw(417));
  // A dispersed ballistic shot in vacuum: its time of flight to the ground.
  const auto earth = post::planets::spherical_earth();
  const post::test::PointMassVacuumSimulator base(earth, post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.1, 0.2, 10.0, 0.3},
                                                  post::PointMassGravity<>(earth.gravitational_parameter));
  const auto fly = [&](std::uint64_t, const std::vector<double>& v) {
    post::LaunchSite<> site{0.1, 0.2, 10.0, 0.3, v[0], v[1], 0.3};
    const auto result = base.with_site(site).run(
        {{.name = "shot", .stage = post::Stage<>{100.0, 0.0}, .step = 0.1, .end = {"altitude", 0.0}}});
    return result.final.variables.time;
  };
  post::ThreadPool one(1), two(2);
  const auto serial = post::run_study(study, 0, 40, one, fly);
  const auto parallel = post::run_study(study, 0, 40, two, fly);
  CHECK(serial == parallel);
  CHECK(post::run_study(study, 17, 1, two, fly).front() == serial[17]);
  // The flat, non-turning Earth's t = 2 v sin(gamma) / g to its error, about 1 % (the turning
  // Earth's centrifugal and Coriolis terms, the 10 m start).
  const auto v = study.draw(3);
  CHECK(serial[3] == doctest::Approx(2.0 * v[0] * std::sin(v[1]) / 9.8).epsilon(1.5e-2));
}

TEST_CASE("bad dispersions are refused with the input named") {
  CHECK_THROWS_WITH_AS(
      post::DispersionStudy(1, {{"mass", post::Normal{1.0, -0.1}}}),
      doctest::Contains("the dispersed input 'mass': a normal distribution of mean 1 and deviation -0.1"),
      post::InputError);
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, {{"isp", post::Uniform{2.0, 1.0}}}),
                       doctest::Contains("uniform distribution on [2, 1]"), post::InputError);
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, {{"cd", post::TruncatedNormal{0.0, 1.0, 20.0, 30.0}}}),
                       doctest::Contains("keeps a probability of"), post::InputError);
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, {{"t", post::TabulatedDistribution{{0.0, 1.0}, {0.0, 0.9}}}}),
                       doctest::Contains("not a distribution function"), post::InputError);
  Eigen::MatrixXd c(3, 3);
  c << 1.0, 0.9, 0.9, 0.9, 1.0, -0.9, 0.9, -0.9, 1.0;
  const std::vector<post::DispersedInput> three{{"a", post::Normal{}}, {"b", post::Normal{}}, {"c", post::Normal{}}};
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, three, c), doctest::Contains("not positive semi-definite"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, three, Eigen::MatrixXd::Identity(2, 2)),
                       doctest::Contains("2 x 2 for 3 dispersed inputs"), post::InputError);
  Eigen::MatrixXd asymmetric = Eigen::MatrixXd::Identity(3, 3);
  asymmetric(0, 1) = 0.5;
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, three, asymmetric), doctest::Contains("not symmetric"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(post::summarize({1.0, std::nan("")}, "altitude"),
                       doctest::Contains("the value 1 of 'altitude' is not finite"), post::InputError);
}
