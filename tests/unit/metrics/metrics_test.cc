// Tests for lib/metrics: single-sinusoid fit, directedness, orbit closure, energy drift.
// Closed forms only: exact sinusoids, lines, circles and ellipses whose answers are known.

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "metrics/directedness.h"
#include "metrics/orbit_closure.h"
#include "metrics/single_frequency.h"

namespace xstiff {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sample times k·dt, k = 0 … n−1
Eigen::ArrayXd Times(Eigen::Index n, double dt) {
  return Eigen::ArrayXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) * dt;
}

// the call must throw std::invalid_argument whose message mentions `needle`
void ExpectInvalidArgument(const std::function<void()>& call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "expected std::invalid_argument mentioning '" << needle << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

// two orthogonal modes in a 2-joint configuration space, as in the uncoupled Fig. 2
// pendulum: a slow mode with most of the displacement, a fast one with little
struct TwoModeMotion {
  Eigen::MatrixXd q;   // (N x 2), rad
  Eigen::MatrixXd qd;  // (N x 2), rad/s
};

TwoModeMotion MakeTwoModeMotion(double slow_amplitude, double fast_amplitude) {
  const double omega_slow = 5.65, omega_fast = 36.0;  // rad/s
  const Eigen::ArrayXd t = Times(10001, 1e-3);
  const Eigen::Vector2d zeta_slow = Eigen::Vector2d(1, 1).normalized();
  const Eigen::Vector2d zeta_fast = Eigen::Vector2d(1, -1).normalized();
  const Eigen::VectorXd slow = slow_amplitude * (omega_slow * t).sin();
  const Eigen::VectorXd fast = fast_amplitude * (omega_fast * t + 0.3).sin();
  const Eigen::VectorXd slow_rate = slow_amplitude * omega_slow * (omega_slow * t).cos();
  const Eigen::VectorXd fast_rate = fast_amplitude * omega_fast * (omega_fast * t + 0.3).cos();
  TwoModeMotion motion;
  motion.q = slow * zeta_slow.transpose() + fast * zeta_fast.transpose();
  motion.qd = slow_rate * zeta_slow.transpose() + fast_rate * zeta_fast.transpose();
  return motion;
}

// ---------------------------------------------------------------- single_frequency

TEST(MetricsSingleFrequency, PureSinusoidIsFitExactly) {
  const double omega = 7.07, dt = 1e-3;  // 1 kHz for 10 s
  const Eigen::ArrayXd t = Times(10001, dt);
  const Eigen::VectorXd x = 0.3 + 1.5 * (omega * t + 0.4).sin();
  const SinusoidFit fit = FitSingleSinusoid(x, dt);
  EXPECT_GT(fit.fit, 0.9999);
  EXPECT_NEAR(fit.omega / omega, 1.0, 1e-4);
  EXPECT_NEAR(fit.amplitude, 1.5, 1e-6);
  EXPECT_NEAR(fit.offset, 0.3, 1e-6);
}

TEST(MetricsSingleFrequency, ShortRecordIsRefinedBeyondTheBinSpacing) {
  // 2.5 cycles only: the periodogram bin is coarse, the least-squares refinement is not
  const double omega = std::sqrt(10.0), dt = 0.01;
  const Eigen::ArrayXd t = Times(501, dt);
  const Eigen::VectorXd x = -2.0 * (omega * t).cos() + 0.1;
  const SinusoidFit fit = FitSingleSinusoid(x, dt);
  EXPECT_GT(fit.fit, 1 - 1e-9);
  EXPECT_NEAR(fit.omega / omega, 1.0, 1e-6);
  EXPECT_NEAR(fit.amplitude, 2.0, 1e-5);
}

TEST(MetricsSingleFrequency, RecordShorterThanACycle) {
  // a third of a cycle: the periodogram peak is several bins off, the fit walks back
  const double omega = 0.2, dt = 1e-3;
  const Eigen::ArrayXd t = Times(10001, dt);
  const Eigen::VectorXd x = (omega * t).sin();
  const SinusoidFit fit = FitSingleSinusoid(x, dt);
  EXPECT_GT(fit.fit, 1 - 1e-9);
  EXPECT_NEAR(fit.omega / omega, 1.0, 1e-6);
}

TEST(MetricsSingleFrequency, EqualTwoFrequencySumExplainsHalf) {
  const double dt = 1e-3;
  const Eigen::ArrayXd t = Times(10001, dt);
  const Eigen::VectorXd x = (5.65 * t).sin() + (36.0 * t).sin();
  const SinusoidFit fit = FitSingleSinusoid(x, dt);
  EXPECT_NEAR(fit.fit, 0.5, 0.01);
  const bool slow = std::abs(fit.omega / 5.65 - 1) < 1e-3;
  const bool fast = std::abs(fit.omega / 36.0 - 1) < 1e-3;
  EXPECT_TRUE(slow || fast) << "omega = " << fit.omega;
  EXPECT_NEAR(fit.amplitude, 1.0, 0.01);
}

TEST(MetricsSingleFrequency, SlowModeCarriesPositionFastModeDominatesVelocity) {
  // fast amplitude 0.25: 6 % of the position variance but 72 % of the velocity variance
  const TwoModeMotion motion = MakeTwoModeMotion(1.0, 0.25);
  const Eigen::VectorXd slow_q = motion.q.rowwise().sum() / std::sqrt(2.0);
  const Eigen::VectorXd slow_qd = motion.qd.rowwise().sum() / std::sqrt(2.0);
  const Eigen::VectorXd mixed_q = motion.q.col(0);
  const Eigen::VectorXd mixed_qd = motion.qd.col(0);
  const SinusoidFit q_fit = FitSingleSinusoid(mixed_q, 1e-3);
  const SinusoidFit qd_fit = FitSingleSinusoid(mixed_qd, 1e-3);

  // position: looks like one slow sinusoid; velocity: the fast mode wins, fit far from 1
  EXPECT_NEAR(q_fit.omega, 5.65, 5.65e-3);
  EXPECT_NEAR(q_fit.fit, 1.0 / (1.0 + 0.0625), 0.01);
  EXPECT_NEAR(qd_fit.omega, 36.0, 36e-3);
  EXPECT_NEAR(qd_fit.fit, 81.0 / (81.0 + 5.65 * 5.65), 0.01);
  EXPECT_GT(FrequencySpread({q_fit, qd_fit}), 1.0);

  // the pure slow modal coordinate is one sinusoid in both position and velocity
  EXPECT_GT(FitSingleSinusoid(slow_q, 1e-3).fit, 1 - 1e-9);
  EXPECT_GT(FitSingleSinusoid(slow_qd, 1e-3).fit, 1 - 1e-9);
}

TEST(MetricsSingleFrequency, FitAtAKnownFrequency) {
  const double dt = 1e-3;
  const Eigen::ArrayXd t = Times(5001, dt);
  const Eigen::VectorXd x = (std::sqrt(50.0) * t).sin();
  EXPECT_GT(FitSinusoidAt(x, dt, std::sqrt(50.0)).fit, 1 - 1e-12);
  EXPECT_LT(FitSinusoidAt(x, dt, 2 * std::sqrt(50.0)).fit, 0.01);
}

TEST(MetricsSingleFrequency, ConstantSignalHasNoFrequency) {
  const SinusoidFit fit = FitSingleSinusoid(Eigen::VectorXd::Constant(1000, 2.5), 1e-3);
  EXPECT_EQ(fit.fit, 0);
  EXPECT_EQ(fit.omega, 0);
  EXPECT_EQ(fit.amplitude, 0);
  EXPECT_DOUBLE_EQ(fit.offset, 2.5);
}

TEST(MetricsSingleFrequency, BadInputThrows) {
  ExpectInvalidArgument([] { FitSingleSinusoid(Eigen::VectorXd::Ones(3), 1e-3); },
                        "need at least 4");
  ExpectInvalidArgument([] { FitSingleSinusoid(Eigen::VectorXd::Ones(100), 0.0); }, "dt");
  Eigen::VectorXd with_nan = Eigen::VectorXd::Ones(100);
  with_nan(50) = std::nan("");
  ExpectInvalidArgument([&] { FitSingleSinusoid(with_nan, 1e-3); }, "NaN");
  ExpectInvalidArgument([] { FitSinusoidAt(Eigen::VectorXd::Ones(100), 1e-3, -1.0); },
                        "omega");
}

TEST(MetricsSingleFrequency, FrequencySpreadIsRangeOverMean) {
  std::vector<SinusoidFit> fits(3);
  fits[0].omega = 7.0;
  fits[1].omega = 7.07;
  fits[2].omega = 7.14;
  EXPECT_NEAR(FrequencySpread(fits), 0.14 / 7.07, 1e-12);
  fits[0].omega = fits[2].omega = 7.07;
  EXPECT_EQ(FrequencySpread(fits), 0);
  EXPECT_EQ(FrequencySpread(std::vector<SinusoidFit>(2)), 0);  // all ω = 0
  ExpectInvalidArgument([] { FrequencySpread({}); }, "no fits");
}

// ---------------------------------------------------------------- directedness

TEST(MetricsDirectedness, LineCircleEllipse) {
  const Eigen::Index n = 1000;
  const Eigen::ArrayXd s = Eigen::ArrayXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::Vector3d along = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::MatrixXd line =
      (s.matrix() * along.transpose()).rowwise() + Eigen::RowVector3d(0.1, -0.2, 0.3);
  EXPECT_LT(Directedness(line), 1e-9);

  // one full turn, uniformly in phase; the ellipse rotated by 30° and offset
  const Eigen::ArrayXd theta = 2 * kPi * Eigen::ArrayXd::LinSpaced(n, 0, n - 1) / n;
  Eigen::MatrixXd circle(n, 2);
  circle << theta.cos(), theta.sin();
  EXPECT_NEAR(Directedness(circle), 1.0, 1e-9);
  Eigen::MatrixXd ellipse(n, 2);
  ellipse << theta.cos(), 0.5 * theta.sin();
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(kPi / 6).toRotationMatrix();
  ellipse = (ellipse * rotation.transpose()).rowwise() + Eigen::RowVector2d(3, -1);
  EXPECT_NEAR(Directedness(ellipse), 0.25, 1e-9);
}

TEST(MetricsDirectedness, PrincipalAxesOfAnEllipse) {
  const Eigen::Index n = 400;
  const Eigen::ArrayXd theta = 2 * kPi * Eigen::ArrayXd::LinSpaced(n, 0, n - 1) / n;
  Eigen::MatrixXd ellipse(n, 3);
  ellipse << 0.5 * theta.sin(), 2 * theta.cos(), Eigen::ArrayXd::Zero(n);
  const PrincipalAxes pca = PrincipalComponents(ellipse);
  const double scale = static_cast<double>(n) / (n - 1);  // sample variance
  EXPECT_NEAR(pca.variances(0), 2.0 * scale, 1e-12);      // a²/2
  EXPECT_NEAR(pca.variances(1), 0.125 * scale, 1e-12);
  EXPECT_NEAR(pca.variances(2), 0.0, 1e-12);
  EXPECT_NEAR(pca.axes.col(0).dot(Eigen::Vector3d::UnitY()), 1.0, 1e-12);
  EXPECT_NEAR(pca.axes.col(1).dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR((pca.axes.transpose() * pca.axes - Eigen::Matrix3d::Identity()).norm(), 0,
              1e-12);
}

TEST(MetricsDirectedness, AlignmentOfALine) {
  const Eigen::ArrayXd s = Eigen::ArrayXd::LinSpaced(50, 0.0, 0.2);
  const Eigen::MatrixXd line = s.matrix() * Eigen::RowVector3d(1, 1, 0).normalized();
  EXPECT_NEAR(AlignmentWith(line, Eigen::Vector3d::UnitX()), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(AlignmentWith(line, Eigen::Vector3d(-2, -2, 0)), 1.0, 1e-12);
  EXPECT_NEAR(AlignmentWith(line, Eigen::Vector3d::UnitZ()), 0.0, 1e-12);
}

TEST(MetricsDirectedness, PositionLooksDirectedWhereVelocityIsNot) {
  // the Fig. 2 pitfall: little fast displacement, large fast velocity
  const TwoModeMotion motion = MakeTwoModeMotion(1.0, 0.1);
  EXPECT_LT(Directedness(motion.q), 0.02);   // ≈ 0.1² = 0.01
  EXPECT_GT(Directedness(motion.qd), 0.3);   // ≈ (3.6 / 5.65)² = 0.41
}

TEST(MetricsDirectedness, StillPathAndBadInput) {
  const Eigen::MatrixXd still = Eigen::MatrixXd::Constant(10, 3, 0.7);
  EXPECT_EQ(Directedness(still), 0);
  EXPECT_EQ(AlignmentWith(still, Eigen::Vector3d::UnitX()), 0);
  ExpectInvalidArgument([] { Directedness(Eigen::MatrixXd::Random(2, 3)); }, "at least 3");
  ExpectInvalidArgument([] { Directedness(Eigen::MatrixXd::Random(10, 1)); }, "dims");
  ExpectInvalidArgument(
      [] { AlignmentWith(Eigen::MatrixXd::Random(10, 3), Eigen::Vector2d::UnitX()); },
      "entries");
  ExpectInvalidArgument(
      [] { AlignmentWith(Eigen::MatrixXd::Random(10, 3), Eigen::Vector3d::Zero()); },
      "non-zero");
}

// ---------------------------------------------------------------- orbit_closure

// harmonic orbit of two joints in the phase coordinates (q, qd/ω)
Eigen::MatrixXd HarmonicPhase(double omega, Eigen::Index n, double dt) {
  const Eigen::ArrayXd t = Times(n, dt);
  Eigen::MatrixXd phase(n, 4);
  phase << 0.3 * (omega * t).sin(), 0.3 * (omega * t).cos(), -0.2 * (omega * t + 1).sin(),
      -0.2 * (omega * t + 1).cos();
  return phase;
}

TEST(MetricsOrbitClosure, HarmonicOrbitClosesAtItsPeriod) {
  // P/dt = 888.58…: a fractional shift, so rounding or linear interpolation would fail
  const double omega = std::sqrt(50.0), dt = 1e-3, period = 2 * kPi / omega;
  const Eigen::MatrixXd phase = HarmonicPhase(omega, 5001, dt);
  EXPECT_LT(OrbitClosure(phase, dt, period), 1e-6);
  const double wrong = OrbitClosure(phase, dt, 1.1 * period);
  EXPECT_GT(wrong, 0.1);
  EXPECT_NEAR(wrong, 2 * std::sin(0.1 * kPi), 1e-3);

  // whole-sample shift: exact up to rounding
  EXPECT_LT(OrbitClosure(HarmonicPhase(2 * kPi, 3001, 1e-3), 1e-3, 1.0), 1e-12);
}

TEST(MetricsOrbitClosure, QuasiPeriodicOrbitDoesNotClose) {
  const double omega_slow = 5.65, omega_fast = 36.0, dt = 1e-3;
  const Eigen::ArrayXd t = Times(10001, dt);
  Eigen::MatrixXd phase(t.size(), 2);
  phase << (omega_slow * t).sin() + (omega_fast * t).sin(),
      ((omega_slow * t).cos() * omega_slow + (omega_fast * t).cos() * omega_fast) / omega_slow;
  EXPECT_GT(OrbitClosure(phase, dt, 2 * kPi / omega_slow), 0.5);
}

TEST(MetricsOrbitClosure, PointAndBadInput) {
  EXPECT_EQ(OrbitClosure(Eigen::MatrixXd::Constant(100, 2, 1.0), 0.01, 0.5), 0);
  const Eigen::MatrixXd phase = HarmonicPhase(1.0, 100, 0.01);
  ExpectInvalidArgument([&] { OrbitClosure(phase, 0.01, 2 * kPi); }, "needs at least");
  ExpectInvalidArgument([&] { OrbitClosure(phase, 0.01, 0.001); }, "period");
  ExpectInvalidArgument([&] { OrbitClosure(phase, -0.01, 0.5); }, "dt");
}

TEST(MetricsOrbitClosure, RelativeDrift) {
  EXPECT_EQ(RelativeDrift(Eigen::VectorXd::Constant(1000, 3.2)), 0);
  const Eigen::ArrayXd t = Times(1001, 1e-3);
  const Eigen::VectorXd energy = 2.0 + 0.01 * (10 * t).sin();
  EXPECT_NEAR(RelativeDrift(energy), 0.005, 1e-4);
  const Eigen::VectorXd from_zero = Eigen::VectorXd::LinSpaced(10, 0.0, 1e-15);
  EXPECT_NEAR(RelativeDrift(from_zero), 1e-3, 1e-12);  // floor kTinyEnergy = 1e-12
  ExpectInvalidArgument([] { RelativeDrift(Eigen::VectorXd()); }, "empty");
  ExpectInvalidArgument([] { RelativeDrift(Eigen::VectorXd::Constant(3, NAN)); }, "NaN");
}

}  // namespace
}  // namespace xstiff
