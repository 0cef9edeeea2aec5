/// @file
/// Order analysis of a run-up (RunUpHistory): computed order tracking — the amplitude of each
/// engine order against the speed, from Hann-windowed Fourier coefficients over a few engine
/// revolutions in the angle domain, where an order is one fixed frequency — and a spectrogram
/// (waterfall): the amplitude against speed and frequency [Hz] over the same windows
/// (Blackman–Harris), which shows the resonances, fixed in frequency, beside the order lines.
#pragma once

#include <vector>

#include "torsion/runup.hpp"

namespace torsion {

/// How a run-up is cut into windows for order tracking.
struct OrderWindows {
  double revolutions = 8.0;  ///< window length: orders 1/8 apart are resolved
  double hop = 1.0;          ///< revolutions from one window to the next
};

/// The amplitude of each order in each window of a run-up.
struct OrderCuts {
  std::vector<double> speed_rpm;               ///< at each window's centre
  std::vector<double> orders;                  ///< the orders tracked
  std::vector<std::vector<double>> amplitude;  ///< [order][window]: peak amplitude
};

/// A signal a·sin(q·φ_e + φ) of constant a gives a at order q exactly (whole cycles in a
/// window: q a multiple of 1/revolutions); a slowly changing a, nearly.
OrderCuts TrackOrders(const RunUpHistory& history, int output, const std::vector<double>& orders,
                      int samples_per_revolution, const OrderWindows& windows = {});

/// The amplitude spectrum of each window of a run-up (a waterfall).
struct Spectrogram {
  std::vector<double> speed_rpm;               ///< at each window's centre
  std::vector<double> frequency_hz;            ///< 0 … max, evenly spaced
  std::vector<std::vector<double>> amplitude;  ///< [window][frequency]: peak amplitude
};

/// The spectrogram of output `output` up to max_frequency_hz, over `frequencies` bins.
Spectrogram ComputeSpectrogram(const RunUpHistory& history, int output, double max_frequency_hz,
                               int frequencies, int samples_per_revolution,
                               const OrderWindows& windows = {});

}  // namespace torsion
