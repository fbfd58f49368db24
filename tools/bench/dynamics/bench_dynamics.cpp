// Benchmark of the dynamics core on the BLUE robot (embedded design): D, C q̇, G for 6 DoF
// (Christoffel path, the Jacobian mass matrix + RNEA, and the CRBA + RNEA fast path that forward
// dynamics and the controller use), RNEA, forward dynamics, and
// a 10 s simulation at a 1 kHz control rate with the feedback-linearization controller in
// the loop. Not a test: it prints timings.
//   bench_dynamics [--quick]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/crba.hpp"
#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "analysis/dynamics/simulate.hpp"
#include "check/design_inputs.hpp"

using namespace blue::dynamics;

// Counts heap allocations, to show that the simulation's inner loop makes none.
static long g_allocations = 0;
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// Process CPU time [s]: on a shared, loaded machine wall time counts other processes' slices.
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

template <class F>
double time_per_call(F&& f, long calls) {
  for (long i = 0; i < calls / 10; ++i) f(i);  // warm up
  const double t0 = cpu_now();
  for (long i = 0; i < calls; ++i) f(i);
  return (cpu_now() - t0) / calls;
}

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const blue::design::Design d = blue::design::load_embedded_design();
  const BuiltRobot b = blue::check::build_robot(d);
  const Model& m = b.model;
  const int n = m.nq();
  Data data(m);
  // A fixed set of states (seeded), cycled through so the branch predictor sees variety.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  const int S = 64;
  std::vector<Eigen::VectorXd> qs(S, Eigen::VectorXd(n)), vs(S, Eigen::VectorXd(n)), as(S, Eigen::VectorXd(n));
  for (int s = 0; s < S; ++s)
    for (int i = 0; i < n; ++i) qs[s][i] = U(rng), vs[s][i] = 2 * U(rng), as[s][i] = 5 * U(rng);
  const long calls = quick ? 20000 : 200000;
  double sink = 0;
  const double t_dcg = time_per_call([&](long i) { compute_dcg(m, data, qs[i % S], vs[i % S]); sink += data.Cqd[0]; }, calls);
  const double t_fast = time_per_call(
      [&](long i) {
        mass_matrix(m, data, qs[i % S]);
        bias_forces(m, data, qs[i % S], vs[i % S]);
        gravity_torques(m, data, qs[i % S]);
        sink += data.D(0, 0) + data.bias[0] + data.G[0];
      },
      calls);
  const double t_crba = time_per_call([&](long i) { crba(m, data, qs[i % S]); sink += data.D(0, 0); }, calls);
  const double t_three = time_per_call(
      [&](long i) {
        crba(m, data, qs[i % S]);
        bias_forces(m, data, qs[i % S], vs[i % S]);
        generalized_gravity(m, data, qs[i % S]);
        sink += data.D(0, 0) + data.bias[0] + data.G[0];
      },
      calls);
  const double t_fused = time_per_call(
      [&](long i) {
        crba_bias(m, data, qs[i % S], vs[i % S]);
        sink += data.D(0, 0) + data.bias[0] + data.G[0];
      },
      calls);
  const double t_rnea = time_per_call([&](long i) { sink += rnea(m, data, qs[i % S], vs[i % S], as[i % S])[0]; }, calls);
  const double t_fd = time_per_call([&](long i) { sink += forward_dynamics(m, data, qs[i % S], vs[i % S], as[i % S])[0]; }, calls);
  std::printf("BLUE 6-DoF model, %ld calls each (process CPU time)\n", calls);
  std::printf("  D, C (Christoffel), C q̇, G   compute_dcg         %8.3f us/call\n", 1e6 * t_dcg);
  std::printf("  D + (C q̇ + G) + G             mass_matrix+bias+G  %8.3f us/call\n", 1e6 * t_fast);
  std::printf("  D by CRBA                     crba                %8.3f us/call\n", 1e6 * t_crba);
  std::printf("  D + (C q̇ + G) + G             crba+bias+gravity   %8.3f us/call\n", 1e6 * t_three);
  std::printf("  D, C q̇ + G, G in one pass     crba_bias           %8.3f us/call\n", 1e6 * t_fused);
  std::printf("  RNEA tau(q, q̇, q̈)                                 %8.3f us/call\n", 1e6 * t_rnea);
  std::printf("  forward dynamics (crba_bias, Cholesky)             %8.3f us/call\n", 1e6 * t_fd);
  // 10 s closed loop at 1 kHz on the hip sweep, with saturation and joint limits.
  const DynamicsSpec& spec = *d.dynamics;
  const TrajectorySpec& traj = spec.trajectories.tracking.front();
  SimOptions opt;
  opt.duration = 10.0;
  opt.control_period = 1e-3;
  opt.gains = gains_from_poles(spec.control.pole_dominant, spec.control.pole_fast);
  opt.limit_stiffness = spec.robot.limit_stiffness;
  opt.limit_damping = spec.robot.limit_damping;
  opt.abs_tol = opt.rel_tol = 1e-6;
  Reference ref;
  evaluate_reference(traj, spec.robot.standing, 0.0, ref);
  const int reps = quick ? 2 : 5;
  double best = 1e9;
  SimResult r;
  long allocs_1s = 0, allocs_10s = 0;
  for (int k = 0; k < reps; ++k) {
    const double t0 = cpu_now();
    const long a0 = g_allocations;
    r = simulate(m, b.actuators, &traj, spec.robot.standing, ref.q, ref.qd, opt);
    allocs_10s = g_allocations - a0;
    best = std::min(best, cpu_now() - t0);
  }
  {
    SimOptions o1 = opt;
    o1.duration = 1.0;
    const long a0 = g_allocations;
    (void)simulate(m, b.actuators, &traj, spec.robot.standing, ref.q, ref.qd, o1);
    allocs_1s = g_allocations - a0;
  }
  std::printf("10 s closed-loop simulation (%s, 1 kHz control, dopri5 tol 1e-6): best of %d %8.2f ms\n",
              traj.name.c_str(), reps, 1e3 * best);
  std::printf("  %ld accepted steps, %ld rejected, %ld dynamics evaluations (%.2f us each incl. overhead)\n", r.steps,
              r.rejected, r.rhs_evaluations, 1e6 * best / r.rhs_evaluations);
  std::printf("  heap allocations: %ld for a 1 s run, %ld for a 10 s run (setup only if equal)\n", allocs_1s,
              allocs_10s);
  opt.controlled = false;
  const double t0 = cpu_now();
  r = simulate(m, b.actuators, nullptr, spec.robot.standing, spec.robot.standing, Eigen::VectorXd::Zero(n), opt);
  std::printf("10 s zero-input simulation (joint limits hit): %8.2f ms, %ld steps\n", 1e3 * (cpu_now() - t0), r.steps);
  // Calibration: a dependent floating-point add chain (about 1 ns per add on an idle core).
  volatile double acc = 0;
  const double c0 = cpu_now();
  for (long i = 0; i < 20000000; ++i) acc = acc + 1e-9;
  std::printf("calibration: %.2f ns per dependent add (process CPU time; all times above are CPU time)\n",
              1e9 * (cpu_now() - c0) / 2e7);
  return sink == 12345.678 ? 1 : 0;
}
