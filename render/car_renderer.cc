#include "render/car_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace elevsim {

struct CarRenderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> window;  // OSMesa's default framebuffer (MuJoCo draws off-screen)
  mjModel* m = nullptr;               // a copy, with the off-screen buffer sized to the frame
  mjData* d = nullptr;                // render-only state (exaggerated)
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  EngineIndices idx;
  std::array<int, 4> mount_site{};
  RgbImage frame;
  std::vector<unsigned char> pixels;
  std::unique_ptr<mjvFigure> strip = std::make_unique<mjvFigure>();  // large (its line buffers): on the heap

  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
    if (gl) OSMesaDestroyContext(gl);
  }
};

CarRenderer::CarRenderer(const EngineModel& engine, int width, int height, bool full_quality)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  Impl& r = *impl_;
  if (width < 16 || height < 16 || width > 7680 || height > 4320)
    throw std::runtime_error("frame size " + std::to_string(width) + "x" + std::to_string(height) + " out of range");
  r.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!r.gl) throw std::runtime_error("OSMesa: no off-screen OpenGL context (is libosmesa6 installed?)");
  r.window.resize(4 * 64 * 64);
  if (!OSMesaMakeCurrent(r.gl, r.window.data(), GL_UNSIGNED_BYTE, 64, 64))
    throw std::runtime_error("OSMesa: cannot make the context current");
  r.m = mj_copyModel(nullptr, engine.model());
  r.m->vis.global.offwidth = std::max(width, r.m->vis.global.offwidth);
  r.m->vis.global.offheight = std::max(height, r.m->vis.global.offheight);
  // software rasterising: no multisampling, a modest shadow map
  r.m->vis.quality.offsamples = 0;
  r.m->vis.quality.shadowsize = std::min(r.m->vis.quality.shadowsize, 1024);
  r.d = mj_makeData(r.m);
  r.idx = engine.idx();
  for (int i = 0; i < 4; ++i) r.mount_site[i] = mj_name2id(r.m, mjOBJ_SITE, ("mount" + std::to_string(i + 1)).c_str());
  mjv_defaultScene(&r.scene);
  mjv_defaultCamera(&r.camera);
  mjv_defaultOption(&r.option);
  mjr_defaultContext(&r.context);
  mjv_makeScene(r.m, &r.scene, 4000);
  if (!full_quality) {  // on a CPU rasteriser, shadows and reflections cost 2.3x the frame time
    r.scene.flags[mjRND_SHADOW] = 0;
    r.scene.flags[mjRND_REFLECTION] = 0;
  }
  mjr_makeContext(r.m, &r.context, width >= 1000 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: no off-screen buffer");
  const int cam = mj_name2id(r.m, mjOBJ_CAMERA, "side");
  if (cam >= 0) {
    r.camera.type = mjCAMERA_FIXED;
    r.camera.fixedcamid = cam;
  }
  r.frame.width = width;
  r.frame.height = height;
  r.frame.rgb.resize(3 * width * height);
  r.pixels.resize(3 * width * height);
}

CarRenderer::~CarRenderer() = default;

void CarRenderer::draw_strip(const CarView& cv, const mjrRect& rect) {
  Impl& r = *impl_;
  mjvFigure& f = *r.strip;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof f.title, "%s", cv.strip_title.c_str());
  std::snprintf(f.xlabel, sizeof f.xlabel, "%s", "t - now (s)");
  std::snprintf(f.xformat, sizeof f.xformat, "%s", "%.0f");
  std::snprintf(f.yformat, sizeof f.yformat, "%s", "%.3f");
  f.flg_legend = 0;
  f.flg_extend = 0;
  f.gridsize[0] = 6, f.gridsize[1] = 5;
  const int n = static_cast<int>(std::min<size_t>(std::min(cv.strip_t_s.size(), cv.strip_y.size()), mjMAXLINEPNT));
  f.range[0][0] = n ? static_cast<float>(cv.strip_t_s.front()) : -1;  // the oldest sample first
  f.range[0][1] = 0;
  if (cv.strip_range > 0) {
    f.range[1][0] = static_cast<float>(-cv.strip_range);
    f.range[1][1] = static_cast<float>(cv.strip_range);
  }
  f.linepnt[0] = n;
  for (int i = 0; i < n; ++i) {
    f.linedata[0][2 * i] = static_cast<float>(cv.strip_t_s[i]);
    f.linedata[0][2 * i + 1] = static_cast<float>(cv.strip_y[i]);
  }
  f.linergb[0][0] = 0.84f, f.linergb[0][1] = 0.37f, f.linergb[0][2] = 0.0f;  // the vermillion of the figures
  mjr_figure(rect, &f, &r.context);
}

RgbImage CarRenderer::render(const std::vector<CarView>& views, double k, double force_scale) {
  Impl& r = *impl_;
  if (views.empty()) throw std::logic_error("CarRenderer: nothing to render");
  if (!OSMesaMakeCurrent(r.gl, r.window.data(), GL_UNSIGNED_BYTE, 64, 64))
    throw std::runtime_error("OSMesa: cannot make the context current");
  const int n = static_cast<int>(views.size()), w = width_ / n;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  mjr_rectangle({0, 0, width_, height_}, 0, 0, 0, 1);
  for (int v = 0; v < n; ++v) {
    const CarView& cv = views[v];
    // render-only state: every displacement and the tilt scaled by k
    mju_copy(r.d->qpos, r.m->qpos0, r.m->nq);
    r.d->qpos[r.idx.qpos_x] = k * cv.x_c;
    r.d->qpos[r.idx.qpos_tilt] = k * cv.theta;
    for (int i = 0; i < 4; ++i) r.d->qpos[r.idx.qpos_shoe[i]] = k * cv.x_shoe[i];
    mj_fwdPosition(r.m, r.d);
    mjv_updateScene(r.m, r.d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);

    auto add = [&](int type, double width_m, const double* a, const double* b, const float rgba[4]) {
      if (r.scene.ngeom >= r.scene.maxgeom) return;
      mjvGeom* g = r.scene.geoms + r.scene.ngeom++;
      const mjtNum zero[3] = {0, 0, 0};
      mjv_initGeom(g, type, zero, zero, nullptr, rgba);
      mjv_makeConnector(g, type, width_m, a[0], a[1], a[2], b[0], b[1], b[2]);
      g->category = mjCAT_DECOR;
    };
    // guide-shoe forces: arrows from the mount, along x, length force * scale
    const float force_rgba[4] = {0.95f, 0.25f, 0.1f, 1};
    for (int i = 0; i < 4; ++i) {
      if (r.mount_site[i] < 0 || std::abs(cv.force[i]) < 1e-9) continue;
      const double* p = r.d->site_xpos + 3 * r.mount_site[i];
      const double a[3] = {p[0], p[1] - 0.15, p[2]}, b[3] = {p[0] + force_scale * cv.force[i], p[1] - 0.15, p[2]};
      add(mjGEOM_ARROW, 0.03, a, b, force_rgba);
    }
    // the rail under each roller: its recent displacement, trailing below the roller
    const float rail_rgba[4] = {0.1f, 0.8f, 0.3f, 1};
    for (int i = 0; i < 4; ++i) {
      const auto& h = cv.rail[i];
      if (h.size() < 2 || r.mount_site[i] < 0) continue;
      const double* p = r.d->site_xpos + 3 * r.mount_site[i];
      const double side = p[0] > 0 ? 1 : -1, x0 = side * 1.26 - side * 0.07;  // the rail's face
      for (size_t j = 0; j + 1 < h.size(); ++j) {
        const double a[3] = {x0 + k * h[j], -0.1, p[2] - j * cv.trace_step_m};
        const double b[3] = {x0 + k * h[j + 1], -0.1, p[2] - (j + 1) * cv.trace_step_m};
        add(mjGEOM_CAPSULE, 0.012, a, b, rail_rgba);
      }
    }
    // the rail joints in view: a mark across each rail's face at the joint's height
    const float joint_rgba[4] = {0.95f, 0.85f, 0.1f, 1};
    for (int i : {0, 2}) {  // a top roller of each rail gives the rail's side and the car's centre height
      if (r.mount_site[i] < 0) continue;
      const double* p = r.d->site_xpos + 3 * r.mount_site[i];
      const double side = p[0] > 0 ? 1 : -1, x0 = side * 1.26 - side * 0.07;
      const double z_centre = r.d->xipos[3 * r.idx.car_body + 2];  // the car's centre of mass
      for (double j : cv.joints_m[i / 2]) {
        const double a[3] = {x0 - 0.06, -0.1, z_centre + j}, b[3] = {x0 + 0.06, -0.1, z_centre + j};
        add(mjGEOM_CAPSULE, 0.02, a, b, joint_rgba);
      }
    }
    const mjrRect vp = {v * w, 0, w, height_};
    mjr_render(vp, &r.scene, &r.context);
    mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, vp, cv.title.c_str(), nullptr, &r.context);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, vp, cv.lines_left.c_str(), cv.lines_right.c_str(), &r.context);
    if (!cv.strip_t_s.empty())
      draw_strip(cv, {vp.left + vp.width * 55 / 100, vp.height * 4 / 100, vp.width * 43 / 100, vp.height * 32 / 100});
  }
  mjr_readPixels(r.pixels.data(), nullptr, {0, 0, width_, height_}, &r.context);
  for (int y = 0; y < height_; ++y)  // OpenGL rows are bottom to top
    std::copy_n(r.pixels.data() + 3 * width_ * (height_ - 1 - y), 3 * width_, r.frame.rgb.data() + 3 * width_ * y);
  return r.frame;
}

}  // namespace elevsim
