// The SIMP loop of topopt/simp.cpp on distributed PETSc vectors (topopt/petsc/simp_petsc.hpp).
// Steps and their order are run_simp's OC branch, line for line; sums and maxima over elements
// are MPI_Allreduce'd.
#include "topopt/petsc/simp_petsc.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/input_error.hpp"
#include "core/resource_guard.hpp"
#include "topopt/fe/assembly.hpp"
#include "topopt/petsc/memory_estimate.hpp"
#include "topopt/petsc/petsc_internal.hpp"
#include "topopt/solver/linear_solver.hpp"

namespace blue::topopt {

namespace {

// PETSc (and MPI) initialised on first use, finalised at exit if we initialised it.
struct Session {
  bool mine = false;
  ~Session() {
    if (mine) PetscFinalize();
  }
};

void ensure_petsc() {
  static Session session;
  PetscBool done = PETSC_FALSE;
  PetscInitialized(&done);
  if (done) return;
  petsc::check(PetscInitializeNoArguments(), "PetscInitializeNoArguments");
  session.mine = true;
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);  // errors come back as codes: exceptions
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double allreduce(double v, MPI_Op op) {
  double out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, op, PETSC_COMM_WORLD);
  return out;
}

// A global element vector's local array as a span, for the loops below.
class Array {
 public:
  explicit Array(Vec v) : v_(v) { BLUE_PETSC(VecGetArray(v_, &a_)); }
  ~Array() { VecRestoreArray(v_, &a_); }
  Array(const Array&) = delete;
  Array& operator=(const Array&) = delete;
  double& operator[](std::int64_t i) { return a_[i]; }
 private:
  Vec v_;
  PetscScalar* a_ = nullptr;
};

struct Vecs {
  std::vector<Vec*> all;
  ~Vecs() {
    for (Vec* v : all) VecDestroy(v);
  }
};

void refuse_unsupported(const Problem& p, const SimpOptions& o) {
  if (!p.grid.is3d())
    throw InputError("--solver petsc: runs 3D grids only (blue topopt 3d); use --solver direct or mgcg in 2D");
  if (o.filter == FilterKind::heaviside)
    throw InputError("--solver petsc: the heaviside filter (or --min-member) is not in the PETSc backend yet; use "
                     "--filter density or --solver mgcg");
  if (!o.build_direction.empty())
    throw InputError("--solver petsc: the overhang filter (--build-dir " + o.build_direction +
                     ") is not in the PETSc backend yet; use --build-dir none or --solver mgcg");
  if (o.optimizer != OptimizerKind::oc)
    throw InputError(std::string("--solver petsc: --optimizer ") + to_string(o.optimizer) +
                     " is not in the PETSc backend yet; use --optimizer oc or --solver mgcg");
}

}  // namespace

int petsc_rank() {
  ensure_petsc();
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

int petsc_ranks() {
  ensure_petsc();
  int s = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &s);
  return s;
}

PetscSimpRun run_simp_petsc(const Problem& problem, const SimpOptions& options, const IterationCallback& on_iteration) {
  const Clock::time_point t_start = Clock::now();
  ensure_petsc();
  validate(problem);
  validate(options);
  refuse_unsupported(problem, options);
  PetscSimpRun run;
  run.rank = petsc_rank();
  run.ranks = petsc_ranks();
  const bool root = run.rank == 0;
  const Grid& g = problem.grid;
  const int cases = static_cast<int>(problem.load_cases.size());

  // Memory guard, per rank: the ranks on one node share its RAM.
  run.memory_estimate_per_rank_bytes = estimate_petsc_memory_per_rank_bytes(g, run.ranks, cases);
  MPI_Comm node_comm = MPI_COMM_NULL;
  MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node_comm);
  int node_ranks = 1;
  MPI_Comm_size(node_comm, &node_ranks);
  MPI_Comm_free(&node_comm);
  std::uint64_t limit = options.memory_limit_bytes;
  if (limit == 0)
    limit = static_cast<std::uint64_t>(0.8 * static_cast<double>(physical_memory_bytes()) / std::max(1, node_ranks));
  if (limit > 0 && run.memory_estimate_per_rank_bytes > limit)
    throw InputError("grid " + std::to_string(g.nelx) + " x " + std::to_string(g.nely) + " x " + std::to_string(g.nelz) +
                     " on " + std::to_string(run.ranks) + " ranks with --solver petsc needs about " +
                     gib_text(run.memory_estimate_per_rank_bytes) + " per rank; the limit is " + gib_text(limit) +
                     " per rank (80 % of this node's RAM over its " + std::to_string(node_ranks) +
                     " ranks). Use more nodes (mpirun -n) or a coarser grid.");

  // PRE. What run_simp's SimpModel builds, distributed.
  std::vector<signed char> passive_all = passive_elements(problem);
  check_feasible(problem, options);
  const double E0 = problem.material.youngs_modulus;
  const double Emin = problem.material.emin_ratio * E0;
  const double penal = options.penal;
  const Eigen::Matrix<double, 24, 24> KE(unit_element_stiffness(g, problem.material.poisson_ratio, problem.material.thickness));
  const int reach = std::max(0, static_cast<int>(std::ceil(options.rmin)) - 1);
  petsc::DistributedGrid d(g, reach);
  petsc::DistributedFilter filter(d, options.rmin);
  std::unique_ptr<petsc::ElasticitySolver> solver;
  {
    const std::vector<char> fixed = fixed_dofs(problem);
    solver = std::make_unique<petsc::ElasticitySolver>(d, KE, fixed, E0 * KE(0, 0), options.solver);
  }
  run.levels = solver->levels();

  Vec x = nullptr, xnew = nullptr, xPhys = nullptr, dc = nullptr, dv = nullptr, tmp = nullptr, Ul = nullptr;
  std::vector<Vec> F(static_cast<std::size_t>(cases), nullptr), U(static_cast<std::size_t>(cases), nullptr);
  Vecs owner;  // destroys the vectors above (declared after them, so it goes first)
  for (Vec* v : {&x, &xnew, &xPhys, &dc, &dv, &tmp}) {
    BLUE_PETSC(DMCreateGlobalVector(d.elements, v));
    owner.all.push_back(v);
  }
  BLUE_PETSC(DMCreateLocalVector(d.nodes, &Ul));
  owner.all.push_back(&Ul);
  for (int l = 0; l < cases; ++l) {
    BLUE_PETSC(DMCreateGlobalVector(d.nodes, &F[static_cast<std::size_t>(l)]));
    BLUE_PETSC(DMCreateGlobalVector(d.nodes, &U[static_cast<std::size_t>(l)]));
    owner.all.push_back(&F[static_cast<std::size_t>(l)]);
    owner.all.push_back(&U[static_cast<std::size_t>(l)]);
    BLUE_PETSC(VecSet(U[static_cast<std::size_t>(l)], 0.0));
  }
  {
    const Eigen::MatrixXd Fall = load_matrix(problem);
    for (int l = 0; l < cases; ++l) {
      Array f(F[static_cast<std::size_t>(l)]);
      for (PetscInt k = d.n0[2]; k < d.n0[2] + d.nm[2]; ++k)
        for (PetscInt j = d.n0[1]; j < d.n0[1] + d.nm[1]; ++j)
          for (PetscInt i = d.n0[0]; i < d.n0[0] + d.nm[0]; ++i) {
            const std::int64_t n = g.node(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
            const std::int64_t o = d.owned_node(i, j, k);
            for (int c = 0; c < 3; ++c) f[3 * o + c] = Fall(3 * n + c, l);
          }
    }
    for (int l = 0; l < cases; ++l) solver->zero_fixed(F[static_cast<std::size_t>(l)]);
  }
  std::vector<double> weights(static_cast<std::size_t>(cases));
  for (int l = 0; l < cases; ++l) weights[static_cast<std::size_t>(l)] = problem.load_cases[static_cast<std::size_t>(l)].weight;

  // Passive state of the owned elements; counts of the whole grid.
  const std::int64_t nloc = d.local_elements();
  std::vector<signed char> passive(static_cast<std::size_t>(nloc));
  for (PetscInt k = d.e0[2]; k < d.e0[2] + d.em[2]; ++k)
    for (PetscInt j = d.e0[1]; j < d.e0[1] + d.em[1]; ++j)
      for (PetscInt i = d.e0[0]; i < d.e0[0] + d.em[0]; ++i)
        passive[static_cast<std::size_t>(d.local_element(i, j, k))] =
            passive_all[static_cast<std::size_t>(g.element(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)))];
  const double nel = static_cast<double>(g.element_count());
  double n_solid = 0, n_active = 0;
  for (signed char s : passive_all) {
    n_solid += s > 0;
    n_active += s == 0;
  }
  if (!root) std::vector<signed char>().swap(passive_all);  // rank 0 keeps it for the result
  const bool density = options.filter == FilterKind::density;

  // Volume as a linear function of x: dv . x + volume_offset (topopt/update/oc_update.hpp).
  double volume_offset = 0.0;
  {
    Array a(tmp);
    for (std::int64_t e = 0; e < nloc; ++e) a[e] = passive[static_cast<std::size_t>(e)] == 0 ? 1.0 : 0.0;
  }
  if (density) {
    filter.apply_transpose(tmp, dv);
    volume_offset = n_solid;
  } else {
    BLUE_PETSC(VecSet(dv, 1.0));
  }

  // INIT: the uniform design of run_simp (volfrac over the design elements).
  {
    const double target = options.volfrac * nel - n_solid;
    const double x0 = n_active > 0 ? std::clamp(target / n_active, 0.0, 1.0) : 0.0;
    const bool plain = n_solid == 0 && n_active == nel;
    Array a(x);
    for (std::int64_t e = 0; e < nloc; ++e) {
      const signed char s = passive[static_cast<std::size_t>(e)];
      a[e] = s > 0 ? 1.0 : (s < 0 ? 0.0 : (plain ? options.volfrac : x0));
    }
  }
  BLUE_PETSC(VecCopy(x, xPhys));  // top88: xPhys = x

  auto set_passive = [&](Vec v) {
    Array a(v);
    for (std::int64_t e = 0; e < nloc; ++e) {
      const signed char s = passive[static_cast<std::size_t>(e)];
      if (s) a[e] = s > 0 ? 1.0 : 0.0;
    }
  };
  auto physical = [&]() {
    if (density) filter.apply(x, xPhys);
    else BLUE_PETSC(VecCopy(x, xPhys));
    set_passive(xPhys);
  };
  int last_lin = 0;
  std::vector<std::string> notes;
  Vec Evec = nullptr;
  BLUE_PETSC(DMCreateGlobalVector(d.elements, &Evec));
  owner.all.push_back(&Evec);
  // FE analysis, compliance and dc/dxPhys (run_simp's analyse).
  auto analyse = [&]() {
    {
      Array xp(xPhys), E(Evec);
      for (std::int64_t e = 0; e < nloc; ++e) E[e] = Emin + std::pow(xp[e], penal) * (E0 - Emin);
    }
    solver->assemble(Evec);
    last_lin = 0;
    BLUE_PETSC(VecSet(dc, 0.0));
    double c_local = 0.0;
    for (int l = 0; l < cases; ++l) {
      double res = 0;
      bool conv = true;
      last_lin += solver->solve(F[static_cast<std::size_t>(l)], U[static_cast<std::size_t>(l)], res, conv);
      if (!conv)
        notes.push_back("linear solver did not reach its tolerance in an iteration (relative residual " +
                        std::to_string(res) + ")");
      BLUE_PETSC(DMGlobalToLocalBegin(d.nodes, U[static_cast<std::size_t>(l)], INSERT_VALUES, Ul));
      BLUE_PETSC(DMGlobalToLocalEnd(d.nodes, U[static_cast<std::size_t>(l)], INSERT_VALUES, Ul));
      PetscLogEventBegin(petsc::events().energies, 0, 0, 0, 0);
      const PetscScalar* u = nullptr;
      BLUE_PETSC(VecGetArrayRead(Ul, &u));
      Array xp(xPhys), g_dc(dc), E(Evec);
      const double w = weights[static_cast<std::size_t>(l)];
      std::int64_t e = 0;
      Eigen::Matrix<double, 24, 1> ue;
      for (PetscInt k = d.e0[2]; k < d.e0[2] + d.em[2]; ++k)
        for (PetscInt j = d.e0[1]; j < d.e0[1] + d.em[1]; ++j)
          for (PetscInt i = d.e0[0]; i < d.e0[0] + d.em[0]; ++i, ++e) {
            const std::array<PetscInt, 24> q = petsc::element_local_dofs(d, i, j, k);
            for (int a = 0; a < 24; ++a) ue[a] = u[q[static_cast<std::size_t>(a)]];
            const double c_e = ue.dot(KE * ue);
            c_local += w * E[e] * c_e;
            g_dc[e] -= w * penal * (E0 - Emin) * std::pow(xp[e], penal - 1) * c_e;
          }
      BLUE_PETSC(VecRestoreArrayRead(Ul, &u));
      PetscLogEventEnd(petsc::events().energies, 0, 0, 0, 0);
    }
    return ensure_finite(allreduce(c_local, MPI_SUM), "topology optimization", "compliance");
  };
  auto zero_inactive = [&](Vec v) {
    Array a(v);
    for (std::int64_t e = 0; e < nloc; ++e)
      if (passive[static_cast<std::size_t>(e)]) a[e] = 0.0;
  };
  // Sensitivities d/dxPhys -> d/dx (run_simp's chain).
  auto chain = [&]() {
    switch (options.filter) {
      case FilterKind::none: break;
      case FilterKind::sensitivity:
        filter.sensitivity_filter(x, dc, tmp);
        BLUE_PETSC(VecCopy(tmp, dc));
        break;
      case FilterKind::density:
        zero_inactive(dc);
        filter.apply_transpose(dc, tmp);
        BLUE_PETSC(VecCopy(tmp, dc));
        break;
      case FilterKind::heaviside: break;  // refused above
    }
    zero_inactive(dc);
  };
  // top88's OC update (topopt/update/oc_update.cpp) with the volume summed over the ranks.
  std::vector<double> sB(static_cast<std::size_t>(nloc)), lo(static_cast<std::size_t>(nloc)), hi(static_cast<std::size_t>(nloc));
  const double vol_target = options.volfrac * nel;
  auto oc = [&]() {
    PetscLogEventBegin(petsc::events().oc, 0, 0, 0, 0);
    Array ax(x), adc(dc), adv(dv), anew(xnew);
    for (std::int64_t e = 0; e < nloc; ++e) {
      const std::size_t s = static_cast<std::size_t>(e);
      const double xe = ax[e];
      sB[s] = std::sqrt(std::max(0.0, -adc[e]) / adv[e]);
      const bool act = passive[s] == 0;
      lo[s] = act ? std::max(0.0, xe - options.move) : xe;
      hi[s] = act ? std::min(1.0, xe + options.move) : xe;
    }
    double l1 = 0.0, l2 = 1e9, lmid = 0.5 * (l1 + l2);
    while ((l2 - l1) / (l1 + l2) > 1e-3) {
      lmid = 0.5 * (l2 + l1);
      const double inv = 1.0 / std::sqrt(lmid);
      double v = 0.0;
      for (std::int64_t e = 0; e < nloc; ++e) {
        const std::size_t s = static_cast<std::size_t>(e);
        v += adv[e] * std::max(lo[s], std::min(hi[s], ax[e] * (sB[s] * inv)));
      }
      const double vol = volume_offset + allreduce(v, MPI_SUM);
      if (vol > vol_target) l1 = lmid;
      else l2 = lmid;
    }
    const double inv = 1.0 / std::sqrt(lmid);
    double change = 0.0;
    for (std::int64_t e = 0; e < nloc; ++e) {
      const std::size_t s = static_cast<std::size_t>(e);
      anew[e] = std::max(lo[s], std::min(hi[s], ax[e] * (sB[s] * inv)));
      change = std::max(change, std::abs(anew[e] - ax[e]));
    }
    PetscLogEventEnd(petsc::events().oc, 0, 0, 0, 0);
    return allreduce(change, MPI_MAX);
  };
  auto mean_xphys = [&]() {
    PetscScalar s = 0;
    BLUE_PETSC(VecSum(xPhys, &s));
    return s / nel;
  };
  SimpResult& r = run.result;
  r.problem = problem.name;
  r.grid = g;
  r.thickness = NAN;
  r.options = options;
  r.solver = "petsc";
  r.memory_estimate_bytes = run.memory_estimate_per_rank_bytes * static_cast<std::uint64_t>(run.ranks);
  r.setup_seconds = since(t_start);
  const Clock::time_point t_loop = Clock::now();
  int loop = 0;
  long linear_total = 0;
  double change = 1.0;
  for (;;) {
    if (change <= options.tolx) { r.converged = true; r.stop_reason = "change <= tolx"; break; }
    if (loop >= options.max_iterations) { r.stop_reason = "max_iterations"; break; }
    const Clock::time_point t_it = Clock::now();
    ++loop;
    const double c = analyse();
    chain();
    change = oc();
    std::swap(x, xnew);
    physical();
    IterationRecord it;
    it.iteration = loop;
    it.compliance = c;
    it.volume_fraction = mean_xphys();
    it.change = change;
    it.beta = NAN;
    it.seconds = since(t_it);
    it.linear_iterations = last_lin;
    linear_total += last_lin;
    r.history.push_back(it);
    if (root && on_iteration) on_iteration(it);
  }
  r.iterations = loop;
  r.compliance = r.history.empty() ? analyse() : r.history.back().compliance;
  r.volume_fraction = mean_xphys();
  r.solid_volume = r.volume_fraction * nel * g.h * g.h * g.h;
  r.seconds_per_iteration = loop > 0 ? since(t_loop) / loop : 0.0;
  r.linear_iterations = loop > 0 ? static_cast<double>(linear_total) / loop : 0.0;

  // Rank 0 gathers xPhys in blue's element numbering.
  {
    Vec natural = nullptr, seq = nullptr;
    VecScatter scatter = nullptr;
    BLUE_PETSC(DMDACreateNaturalVector(d.elements, &natural));
    BLUE_PETSC(DMDAGlobalToNaturalBegin(d.elements, xPhys, INSERT_VALUES, natural));
    BLUE_PETSC(DMDAGlobalToNaturalEnd(d.elements, xPhys, INSERT_VALUES, natural));
    BLUE_PETSC(VecScatterCreateToZero(natural, &scatter, &seq));
    BLUE_PETSC(VecScatterBegin(scatter, natural, seq, INSERT_VALUES, SCATTER_FORWARD));
    BLUE_PETSC(VecScatterEnd(scatter, natural, seq, INSERT_VALUES, SCATTER_FORWARD));
    if (root) {
      const PetscScalar* a = nullptr;
      BLUE_PETSC(VecGetArrayRead(seq, &a));
      r.xPhys.resize(g.element_count());
      std::int64_t n = 0;
      for (int k = 0; k < g.nelz; ++k)
        for (int j = 0; j < g.nely; ++j)
          for (int i = 0; i < g.nelx; ++i) r.xPhys[g.element(i, j, k)] = a[n++];
      BLUE_PETSC(VecRestoreArrayRead(seq, &a));
      r.passive = std::move(passive_all);
    }
    VecScatterDestroy(&scatter);
    VecDestroy(&seq);
    VecDestroy(&natural);
  }
  r.notes = problem.notes;
  {
    char b[320];
    std::snprintf(b, sizeof b,
                  "modified SIMP, p = %g, Emin = %g E0; filter %s (rmin = %.4g elements); optimizer %s; solver petsc "
                  "(CG + PCMG, %d levels, Galerkin coarse operators, Chebyshev/Jacobi smoothing; %d MPI ranks)",
                  options.penal, problem.material.emin_ratio, to_string(options.filter), options.rmin,
                  to_string(options.optimizer), run.levels, run.ranks);
    r.notes.push_back(b);
  }
  for (std::string& n : notes) r.notes.push_back(std::move(n));
  r.seconds = since(t_start);
  return run;
}

}  // namespace blue::topopt
