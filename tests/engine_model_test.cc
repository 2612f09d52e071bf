#include "plugin/engine_model.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

ENGINE_TEST(EngineModel, ParametersReadBackFromTheModelAreTable2) {
  const EngineModel e = EngineModel::load("");
  const CarParameters p = e.parameters(), t = test::table2();
  EXPECT_DOUBLE_EQ(p.m_c, t.m_c);
  EXPECT_DOUBLE_EQ(p.I_c, t.I_c);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(p.m_r[i], t.m_r[i]);
    EXPECT_DOUBLE_EQ(p.k1[i], t.k1[i]);
    EXPECT_DOUBLE_EQ(p.c1[i], t.c1[i]);
    EXPECT_DOUBLE_EQ(p.k2[i], t.k2[i]);
    EXPECT_DOUBLE_EQ(p.c2[i], t.c2[i]);
    EXPECT_NEAR(p.h[i], t.h[i], 1e-12);
    EXPECT_DOUBLE_EQ(p.u_max[i], 300);
  }
  EXPECT_NEAR(p.floor_height, -1.2, 1e-12);
}

ENGINE_TEST(EngineModel, LoadCases) {
  const EngineModel heavy = EngineModel::load("", {"heavy"});
  EXPECT_DOUBLE_EQ(heavy.parameters().m_c, 3000);
  EXPECT_DOUBLE_EQ(heavy.parameters().I_c, 6072);
  EXPECT_DOUBLE_EQ(heavy.model()->body_subtreemass[heavy.idx().car_body], 3000);
  const EngineModel m = EngineModel::load("", {"light", 2500, 0});
  EXPECT_DOUBLE_EQ(m.parameters().m_c, 2500);
  EXPECT_DOUBLE_EQ(m.parameters().I_c, 4048 * 1.25);
  const EngineModel mi = EngineModel::load("", {"heavy", 0, 5000});
  EXPECT_DOUBLE_EQ(mi.parameters().m_c, 3000);
  EXPECT_DOUBLE_EQ(mi.parameters().I_c, 5000);
  EXPECT_THROW(EngineModel::load("", {"medium"}), InputError);
  EXPECT_THROW(EngineModel::load("", {"light", -5, 0}), InputError);
}

ENGINE_TEST(EngineModel, RailActuatorsAreExactlyTheContactSpringDamper) {
  // the rail actuators are position/velocity servos on the roller joint: their
  // force is k2 (x_r - x_i) + c2 (v_r - x_i') in N, with k2 in N/m and c2 in N s/m
  const EngineModel e = EngineModel::load("");
  const mjModel* m = e.model();
  DataPtr d = e.make_data();
  const auto& x = e.idx();
  const double xi = 3e-4, vi = -2e-3, xr = -1e-4, vr = 5e-3;
  d->qpos[x.qpos_shoe[2]] = xi;
  d->qvel[x.qpos_shoe[2]] = vi;  // slide joints: dof index = qpos index here
  d->ctrl[x.act_rail_x[2]] = xr;
  d->ctrl[x.act_rail_v[2]] = vr;
  mj_forward(m, d.get());
  const double f = d->actuator_force[x.act_rail_x[2]] + d->actuator_force[x.act_rail_v[2]];
  EXPECT_NEAR(f, 6.71e4 * (xr - xi) + 134 * (vr - vi), 1e-9);
}

ENGINE_TEST(EngineModel, ShoeSpringAndGuideActuatorActAsDerived) {
  // spring 1: force k1 e + c1 e' with e = x_1 - x_c - l1 theta; guide 1: +u on
  // the car at height l1, -u on shoe 1
  const EngineModel e = EngineModel::load("");
  const mjModel* m = e.model();
  DataPtr d = e.make_data();
  const auto& x = e.idx();
  d->qpos[x.qpos_shoe[0]] = 1e-6;  // small: the spring geometry is linear here
  mj_forward(m, d.get());
  EXPECT_NEAR(d->qfrc_passive[x.qpos_shoe[0]], -3e5 * 1e-6, 1e-9);
  EXPECT_NEAR(d->qfrc_passive[x.qpos_x], 3e5 * 1e-6, 1e-9);
  EXPECT_NEAR(d->qfrc_passive[x.qpos_tilt], 2.0 * 3e5 * 1e-6, 1e-8);
  mj_resetData(m, d.get());
  for (int i = 0; i < 4; ++i) d->ctrl[x.act_guide[i]] = 50.0 * (i + 1);
  mj_forward(m, d.get());
  EXPECT_NEAR(d->qfrc_actuator[x.qpos_x], 500, 1e-9);
  EXPECT_NEAR(d->qfrc_actuator[x.qpos_tilt], 2.0 * (50 + 150) - 1.5 * (100 + 200), 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(d->qfrc_actuator[x.qpos_shoe[i]], -50.0 * (i + 1), 1e-9);
  // the force limit is in the model: +-300 N
  d->ctrl[x.act_guide[3]] = 1000;
  mj_forward(m, d.get());
  EXPECT_NEAR(d->qfrc_actuator[x.qpos_shoe[3]], -300, 1e-9);
  EXPECT_NEAR(d->qfrc_actuator[x.qpos_x], 50 + 100 + 150 + 300, 1e-9);
}

ENGINE_TEST(EngineModel, GapSensorsReadTheRollerRelativeToTheCarOnBothRails) {
  // the right-hand springs point the other way; gap_i = x_i - (x_c + h_i theta) on all four
  const EngineModel e = EngineModel::load("");
  DataPtr d = e.make_data();
  const auto& x = e.idx();
  const double delta = 2e-4, xc = 5e-5, th = 1e-5;
  for (int i = 0; i < 4; ++i) d->qpos[x.qpos_shoe[i]] = delta;
  d->qpos[x.qpos_x] = xc;
  d->qpos[x.qpos_tilt] = th;
  mj_forward(e.model(), d.get());
  const double h[4] = {2.0, -1.5, 2.0, -1.5};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(x.gap_sign[i] * (d->sensordata[x.s_gap[i]] - x.gap_rest[i]), delta - xc - h[i] * th, 1e-9) << i;
}

using test::edited_car_model;

void expect_load_error(const std::string& file, const std::string& fragment) {
  try {
    EngineModel::load(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

ENGINE_TEST(EngineModel, BadModelsGetAClearMessage) {
  expect_load_error(edited_car_model("<jointpos name=\"tilt\" joint=\"car_tilt\"/>", ""), "no sensor named 'tilt'");
  expect_load_error(edited_car_model("<position kp=\"6.71e4\"/>", "<position kp=\"-6.71e4\"/>"), "rail_x1");
  expect_load_error(edited_car_model("mass=\"2000\"", "mass=\"-2000\""), "MuJoCo cannot load");
  expect_load_error(edited_car_model("<mujoco model", "<mujoco model><broken"), "MuJoCo cannot load");
  expect_load_error(edited_car_model("tendon=\"spring3\" gear=\"-1\"", "tendon=\"spring3\" gear=\"1\""), "guide3");
  // properties that would make the engine depart from the analytic model
  expect_load_error(edited_car_model("<joint name=\"shoe2_x\" type=\"slide\" axis=\"1 0 0\"/>",
                                     "<joint name=\"shoe2_x\" type=\"slide\" axis=\"1 0 0\" armature=\"20\"/>"),
                    "joint 'shoe2_x' must have no armature");
  expect_load_error(edited_car_model("<joint name=\"car_tilt\" type=\"hinge\" axis=\"0 1 0\"/>",
                                     "<joint name=\"car_tilt\" type=\"hinge\" axis=\"0 1 0\" pos=\"0 0 1\"/>"),
                    "joint 'car_tilt' must sit at its body's origin");
  expect_load_error(edited_car_model("<joint name=\"car_x\" type=\"slide\" axis=\"1 0 0\"/>",
                                     "<joint name=\"car_x\" type=\"slide\" axis=\"1 0 0\" damping=\"50\"/>"),
                    "joint 'car_x'");
  expect_load_error(
      edited_car_model("<position name=\"rail_x1\" class=\"rail_stiffness\" joint=\"shoe1_x\"/>",
                       "<position name=\"rail_x1\" class=\"rail_stiffness\" joint=\"shoe1_x\" gear=\"2\"/>"),
      "rail_x1");
  expect_load_error(edited_car_model("<velocity name=\"rail_v1\" class=\"rail_damping\" joint=\"shoe1_x\"/>",
                                     "<velocity name=\"rail_v1\" class=\"rail_damping\" joint=\"shoe2_x\"/>"),
                    "rail_v1");
  EXPECT_THROW(EngineModel::load("/nonexistent/car.xml"), InputError);
}

ENGINE_TEST(EngineModel, UserModelOfTheSameStructureLoads) {
  const std::string f = edited_car_model("mass=\"2000\"", "mass=\"2600\"");
  const EngineModel e = EngineModel::load(f);
  EXPECT_DOUBLE_EQ(e.parameters().m_c, 2600);
}

}  // namespace
}  // namespace elevsim
