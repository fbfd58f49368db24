// The SIMP optimization of topopt/simp.cpp on distributed PETSc vectors (topopt/petsc/simp_petsc.hpp):
// the steps of a design iteration (SimpSteps) on the distributed grid, run by simp.cpp's loop
// (run_oc_loop); sums and maxima over elements are MPI_Allreduce'd.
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


// What run_simp's SimpModel and its OC steps do, on the distributed grid: the element
// stiffness, the node and element DMDAs, the filter, the solver, and the distributed vectors of
// the design (x, xPhys, dc, ...) and of the load cases (F, U).
class DistributedSteps final : public SimpSteps {
 public:
  // PRE and INIT: everything built once, and the uniform starting design.
  DistributedSteps(const Problem& problem, const SimpOptions& options, bool root)
      : g_(problem.grid),
        opt_(options),
        E0_(problem.material.youngs_modulus),
        Emin_(problem.material.emin_ratio * E0_),
        KE_(unit_element_stiffness(g_, problem.material.poisson_ratio, problem.material.thickness)),
        d_(g_, std::max(0, static_cast<int>(std::ceil(options.rmin)) - 1)),
        filter_(d_, options.rmin),
        nel_(static_cast<double>(g_.element_count())),
        vol_target_(options.volfrac * nel_),
        root_(root) {
    {
      const std::vector<char> fixed = fixed_dofs(problem);
      solver_ = std::make_unique<petsc::ElasticitySolver>(d_, KE_, fixed, E0_ * KE_(0, 0), options.solver);
    }
    for (Vec* v : {&x_, &xnew_, &xPhys_, &dc_, &dv_, &tmp_, &E_}) create(v, DMCreateGlobalVector(d_.elements, v));
    create(&Ul_, DMCreateLocalVector(d_.nodes, &Ul_));
    load_cases(problem);
    passive_state(problem);
    volume_function();
    initial_design();
  }
  ~DistributedSteps() override {
    for (Vec* v : owned_) VecDestroy(v);
  }
  DistributedSteps(const DistributedSteps&) = delete;
  DistributedSteps& operator=(const DistributedSteps&) = delete;

  int levels() const { return solver_->levels(); }
  std::vector<std::string> take_notes() { return std::move(notes_); }
  // Rank 0 receives xPhys in blue's element numbering and the passive state (collective).
  void gather(SimpResult& r);

  // 2) FE analysis and 3) compliance and dc/dxPhys (run_simp's analyse).
  double analyse() override;
  // 4) Sensitivities d/dxPhys -> d/dx (run_simp's chain; heaviside is refused).
  void chain(double) override {
    switch (opt_.filter) {
      case FilterKind::none: break;
      case FilterKind::sensitivity:
        filter_.sensitivity_filter(x_, dc_, tmp_);
        BLUE_PETSC(VecCopy(tmp_, dc_));
        break;
      case FilterKind::density:
        zero_inactive(dc_);
        filter_.apply_transpose(dc_, tmp_);
        BLUE_PETSC(VecCopy(tmp_, dc_));
        break;
      case FilterKind::heaviside: break;  // refused
    }
    zero_inactive(dc_);
  }
  // 5) top88's OC update (topopt/update/oc_update.cpp) with the volume summed over the ranks.
  double update() override;
  // xPhys from x: density filter, passive values.
  void physical(double) override {
    if (opt_.filter == FilterKind::density) filter_.apply(x_, xPhys_);
    else BLUE_PETSC(VecCopy(x_, xPhys_));
    set_passive(xPhys_);
  }
  double mean_density() override {
    PetscScalar s = 0;
    BLUE_PETSC(VecSum(xPhys_, &s));
    return s / nel_;
  }
  int linear_iterations() const override { return last_lin_; }

 private:
  void create(Vec* v, PetscErrorCode code) {
    BLUE_PETSC(code);
    owned_.push_back(v);
  }
  // F of every load case in the node DMDA's layout (supported dofs 0), U = 0, the weights.
  void load_cases(const Problem& problem) {
    const int cases = static_cast<int>(problem.load_cases.size());
    F_.assign(static_cast<std::size_t>(cases), nullptr);
    U_.assign(static_cast<std::size_t>(cases), nullptr);
    for (int l = 0; l < cases; ++l) {
      Vec &f = F_[static_cast<std::size_t>(l)], &u = U_[static_cast<std::size_t>(l)];
      create(&f, DMCreateGlobalVector(d_.nodes, &f));
      create(&u, DMCreateGlobalVector(d_.nodes, &u));
      BLUE_PETSC(VecSet(u, 0.0));
      weights_.push_back(problem.load_cases[static_cast<std::size_t>(l)].weight);
    }
    const Eigen::MatrixXd Fall = load_matrix(problem);
    for (int l = 0; l < cases; ++l) {
      Array f(F_[static_cast<std::size_t>(l)]);
      for (PetscInt k = d_.n0[2]; k < d_.n0[2] + d_.nm[2]; ++k)
        for (PetscInt j = d_.n0[1]; j < d_.n0[1] + d_.nm[1]; ++j)
          for (PetscInt i = d_.n0[0]; i < d_.n0[0] + d_.nm[0]; ++i) {
            const std::int64_t n = g_.node(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
            const std::int64_t o = d_.owned_node(i, j, k);
            for (int c = 0; c < 3; ++c) f[3 * o + c] = Fall(3 * n + c, l);
          }
    }
    for (Vec f : F_) solver_->zero_fixed(f);
  }
  // Passive state of the owned elements; counts of the whole grid (rank 0 keeps the whole state
  // for the result).
  void passive_state(const Problem& problem) {
    passive_all_ = passive_elements(problem);
    nloc_ = d_.local_elements();
    passive_.resize(static_cast<std::size_t>(nloc_));
    for (PetscInt k = d_.e0[2]; k < d_.e0[2] + d_.em[2]; ++k)
      for (PetscInt j = d_.e0[1]; j < d_.e0[1] + d_.em[1]; ++j)
        for (PetscInt i = d_.e0[0]; i < d_.e0[0] + d_.em[0]; ++i)
          passive_[static_cast<std::size_t>(d_.local_element(i, j, k))] = passive_all_[static_cast<std::size_t>(
              g_.element(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)))];
    for (signed char s : passive_all_) {
      n_solid_ += s > 0;
      n_active_ += s == 0;
    }
    if (!root_) std::vector<signed char>().swap(passive_all_);
  }
  // Volume as a linear function of x: dv . x + volume_offset (topopt/update/oc_update.hpp).
  void volume_function() {
    {
      Array a(tmp_);
      for (std::int64_t e = 0; e < nloc_; ++e) a[e] = passive_[static_cast<std::size_t>(e)] == 0 ? 1.0 : 0.0;
    }
    if (opt_.filter == FilterKind::density) {
      filter_.apply_transpose(tmp_, dv_);
      volume_offset_ = n_solid_;
    } else {
      BLUE_PETSC(VecSet(dv_, 1.0));
    }
  }
  // INIT: the uniform design of run_simp; xPhys = x (top88).
  void initial_design() {
    const double x0 = initial_design_value(opt_, nel_, n_solid_, n_active_);
    {
      Array a(x_);
      for (std::int64_t e = 0; e < nloc_; ++e) {
        const signed char s = passive_[static_cast<std::size_t>(e)];
        a[e] = s > 0 ? 1.0 : (s < 0 ? 0.0 : x0);
      }
    }
    BLUE_PETSC(VecCopy(x_, xPhys_));
  }
  void set_passive(Vec v) {
    Array a(v);
    for (std::int64_t e = 0; e < nloc_; ++e) {
      const signed char s = passive_[static_cast<std::size_t>(e)];
      if (s) a[e] = s > 0 ? 1.0 : 0.0;
    }
  }
  void zero_inactive(Vec v) {
    Array a(v);
    for (std::int64_t e = 0; e < nloc_; ++e)
      if (passive_[static_cast<std::size_t>(e)]) a[e] = 0.0;
  }

  Grid g_;
  SimpOptions opt_;
  double E0_ = NAN, Emin_ = NAN;
  Eigen::Matrix<double, 24, 24> KE_;
  petsc::DistributedGrid d_;
  petsc::DistributedFilter filter_;
  std::unique_ptr<petsc::ElasticitySolver> solver_;
  double nel_ = 0, vol_target_ = 0;
  bool root_ = false;
  Vec x_ = nullptr, xnew_ = nullptr, xPhys_ = nullptr, dc_ = nullptr, dv_ = nullptr, tmp_ = nullptr, E_ = nullptr;
  Vec Ul_ = nullptr;  // ghosted U of one load case
  std::vector<Vec> F_, U_;
  std::vector<Vec*> owned_;  // destroyed by ~DistributedSteps, before the DMs
  std::vector<double> weights_;
  std::int64_t nloc_ = 0;
  std::vector<signed char> passive_, passive_all_;
  double n_solid_ = 0, n_active_ = 0, volume_offset_ = 0;
  std::vector<double> sB_, lo_, hi_;  // OC work arrays
  int last_lin_ = 0;
  std::vector<std::string> notes_;
};

double DistributedSteps::analyse() {
  const double penal = opt_.penal;
  {
    Array xp(xPhys_), E(E_);
    for (std::int64_t e = 0; e < nloc_; ++e) E[e] = Emin_ + std::pow(xp[e], penal) * (E0_ - Emin_);
  }
  solver_->assemble(E_);
  last_lin_ = 0;
  BLUE_PETSC(VecSet(dc_, 0.0));
  double c_local = 0.0;
  for (std::size_t l = 0; l < F_.size(); ++l) {
    double res = 0;
    bool conv = true;
    last_lin_ += solver_->solve(F_[l], U_[l], res, conv);
    if (!conv)
      notes_.push_back("linear solver did not reach its tolerance in an iteration (relative residual " +
                       std::to_string(res) + ")");
    BLUE_PETSC(DMGlobalToLocalBegin(d_.nodes, U_[l], INSERT_VALUES, Ul_));
    BLUE_PETSC(DMGlobalToLocalEnd(d_.nodes, U_[l], INSERT_VALUES, Ul_));
    PetscLogEventBegin(petsc::events().energies, 0, 0, 0, 0);
    const PetscScalar* u = nullptr;
    BLUE_PETSC(VecGetArrayRead(Ul_, &u));
    Array xp(xPhys_), g_dc(dc_), E(E_);
    const double w = weights_[l];
    std::int64_t e = 0;
    Eigen::Matrix<double, 24, 1> ue;
    for (PetscInt k = d_.e0[2]; k < d_.e0[2] + d_.em[2]; ++k)
      for (PetscInt j = d_.e0[1]; j < d_.e0[1] + d_.em[1]; ++j)
        for (PetscInt i = d_.e0[0]; i < d_.e0[0] + d_.em[0]; ++i, ++e) {
          const std::array<PetscInt, 24> q = petsc::element_local_dofs(d_, i, j, k);
          for (int a = 0; a < 24; ++a) ue[a] = u[q[static_cast<std::size_t>(a)]];
          const double c_e = ue.dot(KE_ * ue);
          c_local += w * E[e] * c_e;
          g_dc[e] -= w * penal * (E0_ - Emin_) * std::pow(xp[e], penal - 1) * c_e;
        }
    BLUE_PETSC(VecRestoreArrayRead(Ul_, &u));
    PetscLogEventEnd(petsc::events().energies, 0, 0, 0, 0);
  }
  return ensure_finite(allreduce(c_local, MPI_SUM), "topology optimization", "compliance");
}

double DistributedSteps::update() {
  PetscLogEventBegin(petsc::events().oc, 0, 0, 0, 0);
  const std::size_t n = static_cast<std::size_t>(nloc_);
  sB_.resize(n);
  lo_.resize(n);
  hi_.resize(n);
  double change = 0.0;
  {
    Array ax(x_), adc(dc_), adv(dv_), anew(xnew_);
    for (std::int64_t e = 0; e < nloc_; ++e) {
      const std::size_t s = static_cast<std::size_t>(e);
      const double xe = ax[e];
      sB_[s] = std::sqrt(std::max(0.0, -adc[e]) / adv[e]);
      const bool act = passive_[s] == 0;
      lo_[s] = act ? std::max(0.0, xe - opt_.move) : xe;
      hi_[s] = act ? std::min(1.0, xe + opt_.move) : xe;
    }
    double l1 = 0.0, l2 = 1e9, lmid = 0.5 * (l1 + l2);
    while ((l2 - l1) / (l1 + l2) > 1e-3) {
      lmid = 0.5 * (l2 + l1);
      const double inv = 1.0 / std::sqrt(lmid);
      double v = 0.0;
      for (std::int64_t e = 0; e < nloc_; ++e) {
        const std::size_t s = static_cast<std::size_t>(e);
        v += adv[e] * std::max(lo_[s], std::min(hi_[s], ax[e] * (sB_[s] * inv)));
      }
      const double vol = volume_offset_ + allreduce(v, MPI_SUM);
      if (vol > vol_target_) l1 = lmid;
      else l2 = lmid;
    }
    const double inv = 1.0 / std::sqrt(lmid);
    for (std::int64_t e = 0; e < nloc_; ++e) {
      const std::size_t s = static_cast<std::size_t>(e);
      anew[e] = std::max(lo_[s], std::min(hi_[s], ax[e] * (sB_[s] * inv)));
      change = std::max(change, std::abs(anew[e] - ax[e]));
    }
  }
  PetscLogEventEnd(petsc::events().oc, 0, 0, 0, 0);
  std::swap(x_, xnew_);
  return allreduce(change, MPI_MAX);
}

void DistributedSteps::gather(SimpResult& r) {
  Vec natural = nullptr, seq = nullptr;
  VecScatter scatter = nullptr;
  BLUE_PETSC(DMDACreateNaturalVector(d_.elements, &natural));
  BLUE_PETSC(DMDAGlobalToNaturalBegin(d_.elements, xPhys_, INSERT_VALUES, natural));
  BLUE_PETSC(DMDAGlobalToNaturalEnd(d_.elements, xPhys_, INSERT_VALUES, natural));
  BLUE_PETSC(VecScatterCreateToZero(natural, &scatter, &seq));
  BLUE_PETSC(VecScatterBegin(scatter, natural, seq, INSERT_VALUES, SCATTER_FORWARD));
  BLUE_PETSC(VecScatterEnd(scatter, natural, seq, INSERT_VALUES, SCATTER_FORWARD));
  if (root_) {
    const PetscScalar* a = nullptr;
    BLUE_PETSC(VecGetArrayRead(seq, &a));
    r.xPhys.resize(g_.element_count());
    std::int64_t n = 0;
    for (int k = 0; k < g_.nelz; ++k)
      for (int j = 0; j < g_.nely; ++j)
        for (int i = 0; i < g_.nelx; ++i) r.xPhys[g_.element(i, j, k)] = a[n++];
    BLUE_PETSC(VecRestoreArrayRead(seq, &a));
    r.passive = std::move(passive_all_);
  }
  VecScatterDestroy(&scatter);
  VecDestroy(&seq);
  VecDestroy(&natural);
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
  check_feasible(problem, options);

  // PRE and INIT, distributed; then simp.cpp's loop on these steps.
  DistributedSteps steps(problem, options, root);
  run.levels = steps.levels();
  SimpResult& r = run.result;
  r.problem = problem.name;
  r.grid = g;
  r.thickness = NAN;
  r.options = options;
  r.solver = "petsc";
  r.memory_estimate_bytes = run.memory_estimate_per_rank_bytes * static_cast<std::uint64_t>(run.ranks);
  r.setup_seconds = since(t_start);
  const Clock::time_point t_loop = Clock::now();
  IterationCallback on_root;
  if (root && on_iteration) on_root = on_iteration;
  run_oc_loop(steps, options, NAN, on_root, r);
  finish_loop(steps, since(t_loop), r);
  r.solid_volume = r.volume_fraction * static_cast<double>(g.element_count()) * g.h * g.h * g.h;
  steps.gather(r);

  r.notes = problem.notes;
  char solver[192];
  std::snprintf(solver, sizeof solver,
                "petsc (CG + PCMG, %d levels, Galerkin coarse operators, Chebyshev/Jacobi smoothing; %d MPI ranks)",
                run.levels, run.ranks);
  r.notes.push_back(method_note(options, problem.material.emin_ratio, solver));
  for (std::string& n : steps.take_notes()) r.notes.push_back(std::move(n));
  r.seconds = since(t_start);
  return run;
}

}  // namespace blue::topopt
