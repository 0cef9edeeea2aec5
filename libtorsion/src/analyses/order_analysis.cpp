#include "torsion/order_analysis.hpp"

#include <cmath>
#include <complex>

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The windows of a history: first sample and length (samples), with their weights.
struct Windows {
  long length = 0, hop = 0, count = 0;
  std::vector<double> weight;
};

// Order tracking: periodic Hann over the window's angle, so whole cycles of one order stay
// orthogonal to the others 2/revolutions away and more. Spectrogram: 4-term Blackman–Harris,
// whose sidelobes (−92 dB) keep an order line from smearing stripes across the colour map.
enum class Taper { kHann, kBlackmanHarris };

Windows MakeWindows(const RunUpHistory& history, int per_revolution, const OrderWindows& spec,
                    Taper taper) {
  Windows w;
  w.length = std::max(4L, std::lround(spec.revolutions * per_revolution));
  w.hop = std::max(1L, std::lround(spec.hop * per_revolution));
  const long samples = static_cast<long>(history.time_s.size());
  w.count = samples < w.length ? 0 : (samples - w.length) / w.hop + 1;
  for (long k = 0; k < w.length; ++k) {
    const double x = 2 * kPi * k / w.length;
    w.weight.push_back(taper == Taper::kHann
                           ? 0.5 - 0.5 * std::cos(x)
                           : 0.35875 - 0.48829 * std::cos(x) + 0.14128 * std::cos(2 * x) -
                                 0.01168 * std::cos(3 * x));
  }
  return w;
}

double CentreSpeed(const RunUpHistory& history, const Windows& w, long window) {
  return history.speed_rpm[window * w.hop + w.length / 2];
}

}  // namespace

OrderCuts TrackOrders(const RunUpHistory& history, int output, const std::vector<double>& orders,
                      int samples_per_revolution, const OrderWindows& spec) {
  const Windows w = MakeWindows(history, samples_per_revolution, spec, Taper::kHann);
  const std::vector<double>& y = history.outputs[output];
  OrderCuts cuts;
  cuts.orders = orders;
  cuts.amplitude.assign(orders.size(), {});
  double weights = 0;
  for (double v : w.weight) weights += v;
  for (long i = 0; i < w.count; ++i) {
    const long first = i * w.hop;
    cuts.speed_rpm.push_back(CentreSpeed(history, w, i));
    double mean = 0;
    for (long k = 0; k < w.length; ++k) mean += w.weight[k] * y[first + k];
    mean /= weights;
    for (std::size_t q = 0; q < orders.size(); ++q) {
      std::complex<double> sum = 0;
      for (long k = 0; k < w.length; ++k)
        sum += w.weight[k] * (y[first + k] - mean) *
               std::polar(1.0, -orders[q] * history.engine_angle_rad[first + k]);
      cuts.amplitude[q].push_back(2.0 * std::abs(sum) / weights);
    }
  }
  return cuts;
}

Spectrogram ComputeSpectrogram(const RunUpHistory& history, int output, double max_frequency_hz,
                               int frequencies, int samples_per_revolution,
                               const OrderWindows& spec) {
  const Windows w = MakeWindows(history, samples_per_revolution, spec, Taper::kBlackmanHarris);
  const std::vector<double>& y = history.outputs[output];
  const std::vector<double>& t = history.time_s;
  Spectrogram s;
  const double df = max_frequency_hz / (frequencies - 1);
  for (int j = 0; j < frequencies; ++j) s.frequency_hz.push_back(j * df);
  for (long i = 0; i < w.count; ++i) {
    const long first = i * w.hop;
    s.speed_rpm.push_back(CentreSpeed(history, w, i));
    // Samples are uneven in time: each weighs its share of the window's time (trapezoid).
    std::vector<double> weight(w.length);
    double weights = 0, mean = 0;
    for (long k = 0; k < w.length; ++k) {
      const long a = std::max(first, first + k - 1),
                 b = std::min(first + w.length - 1, first + k + 1);
      weight[k] = w.weight[k] * 0.5 * (t[b] - t[a]);
      weights += weight[k];
      mean += weight[k] * y[first + k];
    }
    mean /= weights;
    std::vector<std::complex<double>> sum(frequencies, 0.0);
    for (long k = 0; k < w.length; ++k) {
      // e^{−i2π f_j t} by powers of e^{−i2π df t}: one product per frequency.
      const std::complex<double> step = std::polar(1.0, -2 * kPi * df * t[first + k]);
      std::complex<double> z = weight[k] * (y[first + k] - mean);
      for (int j = 0; j < frequencies; ++j, z *= step) sum[j] += z;
    }
    std::vector<double> amplitude(frequencies);
    for (int j = 0; j < frequencies; ++j) amplitude[j] = 2.0 * std::abs(sum[j]) / weights;
    s.amplitude.push_back(std::move(amplitude));
  }
  return s;
}

}  // namespace torsion
