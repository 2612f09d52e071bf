# signal analysis, tables and files: PSD, vibration indicators, CSV/JSON output,
# plots. MuJoCo-free.
add_library(elevsim_analysis STATIC
  atomic_output.cc
  interrupt_cleanup.cc
  csv_table.cc
  mat_file.cc
  seed_statistics.cc
  bootstrap.cc
  decimation.cc
  welch_psd.cc
  indicators.cc
  gnuplot.cc
  vibration_metrics.cc
  frequency_weighting.cc
  ride_quality.cc
  ride_limits.cc
  ride_regions.cc
  spectrogram.cc
  gnuplot_heatmap.cc
  trip_report.cc
  band_rms.cc
)
target_include_directories(elevsim_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_analysis PUBLIC elevsim_common Eigen3::Eigen PkgConfig::FFTW3 PkgConfig::MATIO nlohmann_json::nlohmann_json)
