#include "analysis/spectrogram.h"

#include <stdexcept>

#include "analysis/welch_psd.h"

namespace elevsim {

Spectrogram spectrogram(const std::vector<double>& x, double fs_hz, int frame, int step) {
  if (frame < 8 || step < 1) throw std::invalid_argument("spectrogram: frame >= 8 and step >= 1 samples");
  if (x.size() < static_cast<size_t>(frame)) throw std::invalid_argument("spectrogram: record shorter than one frame");
  Spectrogram s;
  WelchOptions one;
  one.segment = frame;
  for (size_t start = 0; start + frame <= x.size(); start += step) {
    const Spectrum p = welch_psd(std::vector<double>(x.begin() + start, x.begin() + start + frame), fs_hz, one);
    if (s.f_hz.empty()) s.f_hz = p.f_hz;
    s.t_s.push_back((start + 0.5 * frame) / fs_hz);
    s.psd.push_back(p.psd);
  }
  return s;
}

}  // namespace elevsim
