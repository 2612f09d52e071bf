// elevsim render: a video of the car's motion and tilt (H.264 MP4), off-screen
// with OSMesa; one controller, or two side by side on the same rail.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/atomic_output.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "cases/case_pipeline.h"
#include "common/comma_list.h"
#include "common/input_error.h"
#include "render/record_video.h"
#include "render/trip_view.h"

namespace elevsim {

namespace {

// a video's case: 16 s, shown from the warm-up on, the rail a second longer, no indicators
CaseDescription video_case() {
  CaseDescription d;
  d.duration_s = kDefaultWarmup_s + 6;
  d.rail_margin_s = 1;
  d.with_metrics = false;
  return d;
}

struct RenderArgs {
  CaseDescription description = video_case();  // the car, rail, control, preparation and duration
  std::string controller = "passive";
  std::string compare;
  int fps = 30;
  std::string size = "1280x720";
  std::string exaggerate = "auto";
  std::string quality = "fast";
  int png_every = 0;
  std::vector<double> snapshots;
  // --start: the run's time at the first frame (s); the run before it (the
  // warm-up: the controllers' start-up) is simulated, not drawn
  double start_s = kDefaultWarmup_s;
  std::string out = "car.mp4";
  bool overwrite = false;  // --overwrite: replace a results folder (file) that --out names
  std::string trip;        // --trip: the car through the shaft
};

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || x != 'x' || (in >> extra) || w < 16 || h < 16 || w % 2 || h % 2 || w > 7680 || h > 4320)
    throw InputError("--size " + s + ": WIDTHxHEIGHT, even numbers from 16x16 to 7680x4320");
  return {w, h};
}

// --exaggerate: a factor > 0, or 0 for auto
double fixed_exaggeration(const std::string& text) {
  if (text == "auto") return 0;
  double k = 0;
  try {
    size_t used = 0;
    k = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument("");
  } catch (...) {
    throw InputError("--exaggerate: a factor > 0 or auto");
  }
  if (!(k > 0)) throw InputError("--exaggerate: a factor > 0 or auto");
  return k;
}

// the folder of the video's PNG frames and snapshots: beside it, NAME_frames
std::filesystem::path frames_folder(const std::filesystem::path& video) {
  return video.parent_path() / (video.stem().string() + "_frames");
}

// the controllers the video shows (--controller, or --compare's two), and every
// flag checked before any work; an existing video or frames folder refused
// without --overwrite
std::vector<std::string> checked_render(const RenderArgs& a, const CaseDescription& d) {
  if (a.fps < 1 || a.fps > 240) throw InputError("--fps must be in 1..240");
  if (a.png_every < 0) throw InputError("--png-every must be a non-negative frame count");
  if (!(a.start_s >= 0 && a.start_s < d.duration_s))
    throw InputError("--start " + std::to_string(a.start_s) + " s must be within 0..--duration (s), below it");
  for (double t : a.snapshots)
    if (!(t >= a.start_s && t <= d.duration_s))
      throw InputError("--snapshot " + std::to_string(t) + " s is outside the video (--start to --duration, s)");
  std::vector<std::string> names;
  if (a.compare.empty()) {
    names = {a.controller};
  } else {
    names = comma_list(a.compare);
    if (names.size() != 2) throw InputError("--compare: name two controllers, e.g. passive,im-smc");
  }
  for (const auto& n : names)
    if (!is_controller(n)) throw InputError("--compare: unknown controller '" + n + "'");
  check_controller_flags(names, d.control, a.compare.empty() ? "--controller" : "--compare");
  check_preparation_files(names, d.control, d.preparation, a.compare.empty() ? "--controller" : "--compare");
  const std::filesystem::path out(a.out);
  if (out.extension() != ".mp4") throw InputError("--out " + a.out + ": the video file must end in .mp4");
  if (video_frames(a.start_s, d.duration_s, a.fps) < 2)
    throw InputError::about_fields("{duration_s} " + std::to_string(d.duration_s) + " s" +
                                   (a.start_s > 0 ? " from --start " + std::to_string(a.start_s) + " s" : "") +
                                   " at --fps " + std::to_string(a.fps) + " gives fewer than two frames");
  // before the work: a folder there, or a video (or its frames) without --overwrite; the parent is created
  check_output_file(out, a.overwrite, "out", false);
  if (a.png_every > 0 || !a.snapshots.empty()) check_output_folder_free(frames_folder(out), a.overwrite, "out");
  return names;
}

// each controller simulated on the same rail, im-smc and im-smc-map sharing one identification
std::vector<Record> simulate_all(const EngineModel& engine, CaseDescription d, const std::vector<std::string>& names) {
  std::vector<Record> recs;
  SharedPreparation preparation;
  std::vector<std::string> notes;
  for (const auto& name : names) {
    d.controller = name;
    CaseResult r = run_case(engine, d, progress_bar_hooks("simulating " + name), &preparation);
    notes.insert(notes.end(), r.prepared.notes.begin(), r.prepared.notes.end());
    recs.push_back({name, std::move(r.timeseries)});
  }
  print_notes(notes);
  return recs;
}

int run(const RenderArgs& a) {
  const CaseDescription& d = a.description;
  const auto [W, H] = parse_size(a.size);
  const std::vector<std::string> names = checked_render(a, d);
  const double k_fixed = fixed_exaggeration(a.exaggerate);
  const std::filesystem::path out(a.out);

  const EngineModel engine = load_engine(d.car);
  // a trip: the shaft's rails scroll past the rollers, its joints marked
  const std::shared_ptr<const HeightDrivenRail> shaft =
      d.rail.trip ? make_trip_rail(d.rail.spec, *d.rail.trip, engine.parameters().h, d.rail.seed) : nullptr;
  const std::vector<Record> recs = simulate_all(engine, d, names);  // first, then draw
  const double rate = d.sample_rate_hz;                             // the record's sample rate (Hz)
  const double k = k_fixed > 0 ? k_fixed : auto_exaggeration(recs, static_cast<size_t>(std::lround(a.start_s * rate)));
  std::printf("elevsim render: %s, %s car, %dx%d at %d fps, motion and tilt exaggerated x%g (picture only)\n",
              a.compare.empty() ? a.controller.c_str() : a.compare.c_str(), d.car.load.load.c_str(), W, H, a.fps, k);

  VideoPlan plan;
  plan.width = W;
  plan.height = H;
  plan.fps = a.fps;
  plan.full_quality = a.quality == "full";
  plan.start_s = a.start_s;
  plan.end_s = d.duration_s;
  plan.rate_hz = rate;
  plan.exaggeration = k;
  plan.scene = {d.rail.speed_mps, d.car.load.load};
  plan.shaft = shaft.get();
  plan.png_every = a.png_every;
  plan.snapshots = a.snapshots;
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
  std::unique_ptr<OutputFolder> frames;
  if (a.png_every > 0 || !a.snapshots.empty()) frames = std::make_unique<OutputFolder>(frames_folder(out), a.overwrite);
  ProgressBar bar("rendering " + std::to_string(video_frames(plan.start_s, plan.end_s, plan.fps)) + " frames");
  const long written = render_video(
      engine, recs, plan, out, [&](const std::string& name) { return frames->staged(name); },
      [&bar](double f) { bar.update(f); });
  if (frames) frames->commit();
  std::printf("wrote %s (%ld frames, %.2f s)%s\n", a.out.c_str(), written, written / double(a.fps),
              frames ? (" and " + frames->dir().string() + "/").c_str() : "");
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render",
                                     "video of the car's motion and tilt (H.264 MP4, off-screen with OSMesa); "
                                     "one controller, or two side by side (--compare)");
  add_car_options(*sub, a->description.car);
  add_rail_options(*sub, a->description.rail);
  add_trip_option(*sub, a->trip);
  add_control_options(*sub, a->description.control);
  sub->add_option("--controller", a->controller, controller_help())
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  sub->add_option("--compare", a->compare, "two controllers side by side on the same rail, e.g. passive,im-smc");
  sub->add_option("--duration", a->description.duration_s, "simulated time (s); the video shows --start to --duration")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--fps", a->fps, "frames per second of the video")->capture_default_str();
  sub->add_option("--size", a->size, "frame size WIDTHxHEIGHT (pixels, even)")->capture_default_str();
  sub->add_option("--exaggerate", a->exaggerate,
                  "scale of displacements and tilt in the picture only, or auto (the "
                  "largest motion shows as 0.1 m or 0.04 rad)")
      ->capture_default_str();
  sub->add_option("--quality", a->quality, "fast (no shadows or reflections) or full")
      ->check(CLI::IsMember({"fast", "full"}))
      ->capture_default_str();
  sub->add_option("--png-every", a->png_every, "also write every N-th frame as PNG into OUT_frames/");
  sub->add_option("--start", a->start_s,
                  "the run's time at the video's first frame (s), below --duration: the run before it (the "
                  "warm-up, the controllers' start-up) is simulated, not shown; 0 shows the whole run")
      ->capture_default_str();
  sub->add_option("--snapshot", a->snapshots, "also write the frame at T seconds as PNG into OUT_frames/ (repeatable)");
  add_preparation_file_options(*sub, a->description.preparation);
  sub->add_option("--out", a->out, "the video file (.mp4)")->capture_default_str();
  sub->add_flag("--overwrite", a->overwrite, "replace the video (and its _frames folder) if it exists");
  return {sub, [a, sub] {
            apply_trip_option(*sub, a->trip, a->description);
            return run(*a);
          }};
}

}  // namespace elevsim
