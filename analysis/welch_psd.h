#pragma once
// One-sided power spectral density by Welch's method (FFTW).

#include <mutex>
#include <vector>

namespace elevsim {

struct WelchOptions {
  int segment = 4096;    // samples per segment (4.096 s at 1 kHz)
  double overlap = 0.5;  // fraction of a segment shared with the next
  // Hann window; each segment's mean is removed (constant detrend)
};

struct Spectrum {
  std::vector<double> f_hz;  // bin frequencies (Hz)
  std::vector<double> psd;   // one-sided PSD (signal unit^2 / Hz)
  double df() const { return f_hz.size() > 1 ? f_hz[1] - f_hz[0] : 0; }
};

// A record shorter than one segment is analysed as one segment of its own
// length. Integrating psd over f gives the variance of the signal (Parseval).
// FFTW's planner is not thread-safe: every plan in elevsim is made under this lock
std::mutex& fftw_planner_mutex();

Spectrum welch_psd(const std::vector<double>& x, double fs_hz, const WelchOptions& opt = {});

}  // namespace elevsim
