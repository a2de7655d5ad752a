// Single-sinusoid least-squares fit: periodogram peak, then Brent refinement.

#include "metrics/single_frequency.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "common/cancellation.h"

namespace xstiff {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a signal whose spread about its mean is below this fraction of its magnitude is constant
constexpr double kConstantRelTol = 1e-12;

// zero-padding: N_fft ≥ kPadFactor·N, rounded up to a power of two
constexpr int kPadFactor = 4;

// Brent: relative tolerance in ω (≈ √ε, the best a smooth maximum allows), absolute floor
constexpr double kBrentRelTol = 1.5e-8;
constexpr double kBrentAbsTol = 1e-12;  // rad/s
constexpr int kBrentMaxIter = 200;

// bracket walks: at most this many recentrings, triggered within this fraction of a bin
// of an inner bracket edge
constexpr int kMaxBracketWalks = 64;
constexpr double kEdgeFraction = 1e-3;

// a 2×2 Gram matrix with det below this fraction of its diagonal product is singular
constexpr double kSingularGram = 1e-12;

// validate user input; throws with what was wrong and how to fix it
void CheckSignal(const Eigen::Ref<const Eigen::VectorXd>& x, double dt) {
  if (x.size() < kMinSinusoidSamples) {
    throw std::invalid_argument(
        "FitSingleSinusoid: got " + std::to_string(x.size()) + " samples, need at least " +
        std::to_string(kMinSinusoidSamples) + "; simulate longer or sample more often");
  }
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument("FitSingleSinusoid: sample spacing dt = " +
                                std::to_string(dt) + " s must be positive and finite");
  }
  if (!x.allFinite()) {
    throw std::invalid_argument(
        "FitSingleSinusoid: signal contains NaN or Inf; check the simulation for divergence");
  }
}

// the centred signal and the quantities every evaluation of fit(ω) shares
struct CenteredSignal {
  Eigen::ArrayXd x_tilde;  // x − x̄  (N)
  Eigen::ArrayXd t;        // k·dt, s  (N)
  double mean = 0;
  double sst = 0;          // Σ x̃²
  bool constant = false;
};

CenteredSignal Center(const Eigen::Ref<const Eigen::VectorXd>& x, double dt) {
  CenteredSignal signal;
  const Eigen::Index n = x.size();
  signal.mean = x.mean();
  signal.x_tilde = x.array() - signal.mean;
  signal.t = Eigen::ArrayXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) * dt;
  signal.sst = signal.x_tilde.square().sum();
  const double scale = kConstantRelTol * x.cwiseAbs().maxCoeff();
  signal.constant = signal.sst <= static_cast<double>(n) * scale * scale;
  return signal;
}

// fit(ω) by linear least squares in (c, a, b); see the header for the formulas
SinusoidFit EvaluateAt(const CenteredSignal& signal, double omega) {
  SinusoidFit result;
  result.omega = omega;
  result.offset = signal.mean;
  if (signal.constant) return result;

  // centred regressors; their means are needed again for the offset c
  const Eigen::ArrayXd phase = omega * signal.t;
  Eigen::ArrayXd s = phase.sin();
  Eigen::ArrayXd c = phase.cos();
  const double s_mean = s.mean();
  const double c_mean = c.mean();
  s -= s_mean;
  c -= c_mean;

  const double g_ss = s.square().sum();
  const double g_cc = c.square().sum();
  const double g_sc = (s * c).sum();
  const double r_s = (s * signal.x_tilde).sum();
  const double r_c = (c * signal.x_tilde).sum();

  // solve the 2×2 normal equations; near ω = 0 or Nyquist one regressor vanishes, then
  // regress on the other alone
  double a = 0, b = 0;
  const double det = g_ss * g_cc - g_sc * g_sc;
  if (det > kSingularGram * g_ss * g_cc && det > 0) {
    a = (g_cc * r_s - g_sc * r_c) / det;
    b = (g_ss * r_c - g_sc * r_s) / det;
  } else if (g_ss >= g_cc && g_ss > 0) {
    a = r_s / g_ss;
  } else if (g_cc > 0) {
    b = r_c / g_cc;
  }

  const double explained = a * r_s + b * r_c;  // = SST − SSR
  result.fit = std::clamp(explained / signal.sst, 0.0, 1.0);
  result.amplitude = std::hypot(a, b);
  result.offset = signal.mean - a * s_mean - b * c_mean;
  return result;
}

// Brent's method (parabolic interpolation guarded by golden section) minimising f on [a, b]
template <typename F>
double BrentMinimise(const F& f, double a, double b) {
  constexpr double kGolden = 0.3819660112501051;  // (3 − √5)/2
  double x = a + kGolden * (b - a);
  double w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0, e = 0;
  for (int iter = 0; iter < kBrentMaxIter; ++iter) {
    // each evaluation is a pass over the signal: millions of samples take a while
    ThrowIfInterrupted(" while computing metrics; nothing written for this run");
    const double m = 0.5 * (a + b);
    const double tol = kBrentRelTol * std::abs(x) + kBrentAbsTol;
    const double tol2 = 2 * tol;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;

    // try a parabola through (x, w, v); accept it only inside the bracket and shrinking
    bool golden = true;
    if (std::abs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double e_old = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_old) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = (x < m) ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m) ? b - x : a - x;
      d = kGolden * e;
    }

    // never step by less than tol; then shrink the bracket around the best point
    const double u = (std::abs(d) >= tol) ? x + d : x + (d > 0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      if (u < x) b = x; else a = x;
      v = w; fv = fw;
      w = x; fw = fx;
      x = u; fx = fu;
    } else {
      if (u < x) a = u; else b = u;
      if (fu <= fw || w == x) {
        v = w; fv = fw;
        w = u; fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u; fv = fu;
      }
    }
  }
  return x;
}

// index of the largest periodogram bin m ∈ [1, N_fft/2] of the zero-padded signal
Eigen::Index PeriodogramPeak(const Eigen::ArrayXd& x_tilde, Eigen::Index n_fft) {
  std::vector<double> padded(static_cast<size_t>(n_fft), 0.0);
  std::copy(x_tilde.data(), x_tilde.data() + x_tilde.size(), padded.begin());
  std::vector<std::complex<double>> spectrum(static_cast<size_t>(n_fft / 2 + 1));
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft.fwd(spectrum.data(), padded.data(), n_fft);

  Eigen::Index peak = 1;
  double peak_power = -1;
  for (Eigen::Index m = 1; m <= n_fft / 2; ++m) {
    const double power = std::norm(spectrum[static_cast<size_t>(m)]);
    if (power > peak_power) {
      peak_power = power;
      peak = m;
    }
  }
  return peak;
}

}  // namespace

SinusoidFit FitSinusoidAt(const Eigen::Ref<const Eigen::VectorXd>& x, double dt,
                          double omega) {
  CheckSignal(x, dt);
  if (!(omega >= 0) || !std::isfinite(omega)) {
    throw std::invalid_argument("FitSinusoidAt: omega = " + std::to_string(omega) +
                                " rad/s must be non-negative and finite");
  }
  return EvaluateAt(Center(x, dt), omega);
}

SinusoidFit FitSingleSinusoid(const Eigen::Ref<const Eigen::VectorXd>& x, double dt) {
  CheckSignal(x, dt);
  const CenteredSignal signal = Center(x, dt);
  if (signal.constant) {
    SinusoidFit none;
    none.offset = signal.mean;
    return none;
  }

  // candidate: peak bin of the zero-padded periodogram
  Eigen::Index n_fft = 2;
  while (n_fft < kPadFactor * x.size()) n_fft *= 2;
  const Eigen::Index peak = PeriodogramPeak(signal.x_tilde, n_fft);
  const double bin = 2 * kPi / (static_cast<double>(n_fft) * dt);  // rad/s per bin

  // refine inside the neighbouring bins, clipped to [0, Nyquist]; if the maximum sits on
  // an inner edge of the bracket (the periodogram peak is biased, e.g. by a record shorter
  // than a cycle), recentre the bracket on that edge and refine again
  const auto negative_fit = [&signal](double omega) {
    return -EvaluateAt(signal, omega).fit;
  };
  const Eigen::Index last_bin = n_fft / 2;
  Eigen::Index centre = peak;
  double omega_best = bin * static_cast<double>(peak);
  for (int walk = 0; walk <= kMaxBracketWalks; ++walk) {
    const Eigen::Index lo_bin = std::max<Eigen::Index>(centre - 1, 0);
    const Eigen::Index hi_bin = std::min(centre + 1, last_bin);
    const double lo = bin * static_cast<double>(lo_bin);
    const double hi = bin * static_cast<double>(hi_bin);
    omega_best = BrentMinimise(negative_fit, lo, hi);
    const double edge_tol = kEdgeFraction * bin;
    if (omega_best - lo < edge_tol && lo_bin > 0) {
      centre = lo_bin;
    } else if (hi - omega_best < edge_tol && hi_bin < last_bin) {
      centre = hi_bin;
    } else {
      break;
    }
  }

  // Brent finds a local maximum; never return worse than the bin it started from
  const SinusoidFit refined = EvaluateAt(signal, omega_best);
  const SinusoidFit at_bin = EvaluateAt(signal, bin * static_cast<double>(peak));
  return refined.fit >= at_bin.fit ? refined : at_bin;
}

double FrequencySpread(const std::vector<SinusoidFit>& fits) {
  if (fits.empty()) {
    throw std::invalid_argument("FrequencySpread: no fits given; pass at least one signal");
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  double sum = 0;
  for (const SinusoidFit& fit : fits) {
    if (!(fit.omega >= 0) || !std::isfinite(fit.omega)) {
      throw std::invalid_argument("FrequencySpread: omega = " + std::to_string(fit.omega) +
                                  " rad/s must be non-negative and finite");
    }
    lo = std::min(lo, fit.omega);
    hi = std::max(hi, fit.omega);
    sum += fit.omega;
  }
  // all ω equal (including all zero): no spread
  if (hi == lo) return 0;
  const double mean = sum / static_cast<double>(fits.size());
  return (hi - lo) / mean;
}

}  // namespace xstiff
