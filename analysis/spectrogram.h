#pragma once
// Time-frequency view of a signal: the one-sided PSD of Hann-windowed frames
// (each frame one Welch segment, analysis/welch_psd.h), every `step` samples.

#include <vector>

namespace elevsim {

struct Spectrogram {
  std::vector<double> t_s;               // centre time of each frame (s, from the record start)
  std::vector<double> f_hz;              // bin frequencies (Hz)
  std::vector<std::vector<double>> psd;  // psd[frame][bin] (signal unit^2 / Hz)
};

// frame: samples per frame; step: samples between frame starts. Throws
// std::invalid_argument when the record is shorter than one frame.
Spectrogram spectrogram(const std::vector<double>& x, double fs_hz, int frame, int step);

}  // namespace elevsim
