#include "metrics/frequency_resolution.h"

#include <cmath>
#include <cstdio>

namespace xstiff {

std::vector<std::string> FrequencyMetricNames(const MetricValues& values) {
  std::vector<std::string> names;
  for (const auto& [name, value] : values) {
    if (name.rfind("omega:", 0) == 0 || name.rfind("fit:", 0) == 0 || name == "fit_min" || name == "freq_spread") {
      names.push_back(name);
    }
  }
  return names;  // a map's keys: sorted
}

double RecordRateResolving(double omega) {
  const double rate = kResolutionMargin * omega / M_PI;  // ω < π·rate / margin
  const double scale = std::pow(10.0, std::floor(std::log10(rate)) - 1);
  return std::ceil(rate / scale * (1 + 1e-12)) * scale;
}

FrequencyResolution CheckFrequencyResolution(const MetricValues& values, double dt, double omega_max) {
  FrequencyResolution out;
  if (!(dt > 0)) return out;
  const double limit = M_PI / dt / kResolutionMargin;
  double fastest = 0;
  std::string what;
  if (omega_max >= limit) {
    fastest = omega_max;
    what = "the model's stiffest mode";
  }
  for (const auto& [name, value] : values) {
    if (name.rfind("omega:", 0) == 0 && std::isfinite(value) && value >= limit && value > fastest) {
      fastest = value;
      what = "the fitted " + name;
    }
  }
  if (fastest == 0) return out;
  out.undecidable = FrequencyMetricNames(values);
  char line[400];
  std::snprintf(line, sizeof line,
                "frequency metrics not decidable: %s, %.4g rad/s, is not resolved by the recording (%.4g Hz: "
                "Nyquist %.4g rad/s, resolved below %.4g rad/s); record.rate >= %.4g Hz (with timestep <= %.4g s) "
                "resolves it",
                what.c_str(), fastest, 1 / dt, M_PI / dt, limit, RecordRateResolving(fastest),
                1 / RecordRateResolving(fastest));
  out.warning = line;
  return out;
}

}  // namespace xstiff
