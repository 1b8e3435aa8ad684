// Cost of one physics step with the TABV in large_two_story (issue 5, "Speed": physics is a
// stage of the per-stage breakdown). One benchmark iteration = one 1/240 s step; the reported
// time per iteration is the cost per step.
//
//   BM_RollingStep        Tabv::step rolling on its wheels in a 1 m circle (0.5 m/s) at home
//   BM_FlyingStep         Tabv::step flying a 1 m circle (1.0 m/s) 1 m above home
//   BM_BareBoxRestingStep the reference of ../shared/notes/dependencies.md: stepSimulation with
//                         a bare 1.85 kg box resting on the same floor (no controller, no meter)
// Run: build/bench_vehicle --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <memory>
#include <string>

#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "vehicle/tabv.hpp"

namespace {

using tabv::vehicle::Command;
using tabv::vehicle::Modality;
using tabv::vehicle::Phase;
using tabv::vehicle::Tabv;

const tabv::scenarios::Scene& scene() {
  static const tabv::scenarios::Scene s = tabv::scenarios::load_scene("large_two_story", 1);
  return s;
}

void BM_RollingStep(benchmark::State& state) {
  tabv::scenarios::World world(scene().mesh);
  Tabv tabv(world, Tabv::on_ground(scene().home, 0.0));
  // Command velocities are world-frame: turn the velocity with the heading (yaw = 0.5 t).
  const auto command_at = [](double t) {
    return Command::move(Modality::kTerrestrial,
                         0.5 * Eigen::Vector3d(std::cos(0.5 * t), std::sin(0.5 * t), 0), 0.5);
  };
  while (tabv.time_s() < 2.0) tabv.step(command_at(tabv.time_s()));
  for (auto _ : state) tabv.step(command_at(tabv.time_s()));
  if (!tabv.meter().ok() || tabv.phase() != Phase::kRolling || tabv.meter().collisions != 0)
    state.SkipWithError(("vehicle left the circle: " + tabv.meter().status_message).c_str());
  state.SetLabel(std::to_string(world.triangle_count()) + " triangles");
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * tabv.step_s(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RollingStep);

void BM_FlyingStep(benchmark::State& state) {
  tabv::scenarios::World world(scene().mesh);
  Tabv tabv(world, Tabv::in_air(scene().home + Eigen::Vector3d(0, 0, 1.0), 0.0));
  // A velocity circle: rotate the velocity with the sim time (yaw held).
  const auto command_at = [](double t) {
    return Command::move(Modality::kAerial, {std::cos(t), std::sin(t), 0}, 0.0);
  };
  while (tabv.time_s() < 2.0) tabv.step(command_at(tabv.time_s()));
  for (auto _ : state) tabv.step(command_at(tabv.time_s()));
  if (!tabv.meter().ok() || tabv.phase() != Phase::kFlying || tabv.meter().collisions != 0)
    state.SkipWithError(("vehicle left the circle: " + tabv.meter().status_message).c_str());
  state.SetLabel(std::to_string(world.triangle_count()) + " triangles");
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * tabv.step_s(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FlyingStep);

void BM_BareBoxRestingStep(benchmark::State& state) {
  tabv::scenarios::World world(scene().mesh);
  btBoxShape box(btVector3(0.15f, 0.15f, 0.1f));
  btVector3 inertia;
  box.calculateLocalInertia(1.85f, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(1.85f, nullptr, &box, inertia);
  const Eigen::Vector3d home = scene().home;
  info.m_startWorldTransform.setOrigin(btVector3(static_cast<btScalar>(home.x()),
                                                 static_cast<btScalar>(home.y()),
                                                 static_cast<btScalar>(home.z() + 0.1)));
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);
  world.dynamics().addRigidBody(&body);
  const btScalar dt = 1.0f / 240.0f;
  for (int i = 0; i < 240; ++i) world.dynamics().stepSimulation(dt, 0, dt);
  for (auto _ : state) world.dynamics().stepSimulation(dt, 0, dt);
  world.dynamics().removeRigidBody(&body);
}
BENCHMARK(BM_BareBoxRestingStep);

}  // namespace

BENCHMARK_MAIN();
