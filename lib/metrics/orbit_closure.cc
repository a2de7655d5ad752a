// Orbit closure after one nominal period, and relative energy drift.

#include "metrics/orbit_closure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace xstiff {
namespace {

// a trajectory whose RMS spread is below this fraction of its magnitude is a single point
constexpr double kPointRelTol = 1e-12;

// a shift this close to a whole number of samples is taken as whole (no interpolation)
constexpr double kWholeShiftTol = 1e-9;

// P/dt = whole + fraction, 0 ≤ fraction < 1
struct SampleShift {
  Eigen::Index whole = 0;
  double fraction = 0;
};

SampleShift SplitShift(double period, double dt) {
  const double samples = period / dt;
  SampleShift shift;
  shift.whole = static_cast<Eigen::Index>(std::floor(samples));
  shift.fraction = samples - std::floor(samples);
  if (shift.fraction < kWholeShiftTol) {
    shift.fraction = 0;
  } else if (shift.fraction > 1 - kWholeShiftTol) {
    shift.whole += 1;
    shift.fraction = 0;
  }
  return shift;
}

// cubic Lagrange weights for samples at offsets −1, 0, 1, 2 evaluated at offset f
std::array<double, 4> CubicWeights(double f) {
  return {-f * (f - 1) * (f - 2) / 6, (f + 1) * (f - 1) * (f - 2) / 2,
          -(f + 1) * f * (f - 2) / 2, (f + 1) * f * (f - 1) / 6};
}

}  // namespace

double OrbitClosure(const Eigen::Ref<const Eigen::MatrixXd>& phase, double dt,
                    double period) {
  // user input: say what was wrong and how to fix it
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument("OrbitClosure: sample spacing dt = " + std::to_string(dt) +
                                " s must be positive and finite");
  }
  if (!(period >= dt) || !std::isfinite(period)) {
    throw std::invalid_argument("OrbitClosure: period P = " + std::to_string(period) +
                                " s must be finite and at least one sample spacing dt = " +
                                std::to_string(dt) + " s");
  }
  if (phase.cols() < 1) {
    throw std::invalid_argument(
        "OrbitClosure: phase has no columns; pass samples as rows, coordinates as columns");
  }
  if (!phase.allFinite()) {
    throw std::invalid_argument(
        "OrbitClosure: phase contains NaN or Inf; check the simulation for divergence");
  }
  const SampleShift shift = SplitShift(period, dt);
  const bool interpolate = shift.fraction > 0;
  const Eigen::Index n = phase.rows();
  // samples needed beyond the shift: x_{k+j} alone, or x_{k+j−1} … x_{k+j+2}
  const Eigen::Index reach = interpolate ? shift.whole + 2 : shift.whole;
  const Eigen::Index count = n - reach;
  if (count < kMinClosureSamples) {
    throw std::invalid_argument(
        "OrbitClosure: got " + std::to_string(n) + " samples, but a period of " +
        std::to_string(period) + " s at dt = " + std::to_string(dt) + " s needs at least " +
        std::to_string(reach + kMinClosureSamples) + "; simulate at least one period longer");
  }

  // R: RMS distance from the mean; a single point is trivially closed
  const Eigen::RowVectorXd mean = phase.colwise().mean();
  const double r = std::sqrt((phase.rowwise() - mean).rowwise().squaredNorm().mean());
  if (r <= kPointRelTol * phase.cwiseAbs().maxCoeff()) return 0;

  // mean distance between each sample and the (interpolated) sample one period later
  const std::array<double, 4> w = CubicWeights(shift.fraction);
  double sum = 0;
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Index j = k + shift.whole;
    if (interpolate) {
      const Eigen::RowVectorXd later = w[0] * phase.row(j - 1) + w[1] * phase.row(j) +
                                       w[2] * phase.row(j + 1) + w[3] * phase.row(j + 2);
      sum += (later - phase.row(k)).norm();
    } else {
      sum += (phase.row(j) - phase.row(k)).norm();
    }
  }
  return sum / static_cast<double>(count) / r;
}

double RelativeDrift(const Eigen::Ref<const Eigen::VectorXd>& energy) {
  if (energy.size() < 1) {
    throw std::invalid_argument("RelativeDrift: empty energy series; record at least one sample");
  }
  if (!energy.allFinite()) {
    throw std::invalid_argument(
        "RelativeDrift: energy contains NaN or Inf; the simulation diverged");
  }
  const double e0 = energy(0);
  const double largest_change = (energy.array() - e0).abs().maxCoeff();
  return largest_change / std::max(std::abs(e0), kTinyEnergy);
}

}  // namespace xstiff
