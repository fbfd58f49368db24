#include "topopt/simp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <Eigen/SparseCore>

#include "core/input_error.hpp"
#include "core/resource_guard.hpp"
#include "topopt/fe/assembly.hpp"
#include "topopt/filter/density_filter.hpp"
#include "topopt/filter/projection.hpp"
#include "topopt/update/mma_nlopt.hpp"
#include "topopt/update/oc_update.hpp"

namespace blue::topopt {

const char* to_string(FilterKind f) {
  switch (f) {
    case FilterKind::none: return "none";
    case FilterKind::sensitivity: return "sensitivity";
    case FilterKind::density: return "density";
    case FilterKind::heaviside: return "heaviside";
  }
  return "?";
}

const char* to_string(OptimizerKind o) {
  switch (o) {
    case OptimizerKind::oc: return "oc";
    case OptimizerKind::mma: return "mma";
    case OptimizerKind::ccsaq: return "ccsaq";
  }
  return "?";
}

FilterKind parse_filter(const std::string& t) {
  if (t == "none" || t == "0") return FilterKind::none;
  if (t == "sensitivity" || t == "1") return FilterKind::sensitivity;
  if (t == "density" || t == "2") return FilterKind::density;
  if (t == "heaviside" || t == "3") return FilterKind::heaviside;
  throw InputError("--filter = " + t + ": must be one of none, sensitivity, density, heaviside (or top88's ft 1, 2, 3)");
}

OptimizerKind parse_optimizer(const std::string& t) {
  if (t == "oc") return OptimizerKind::oc;
  if (t == "mma") return OptimizerKind::mma;
  if (t == "ccsaq") return OptimizerKind::ccsaq;
  throw InputError("--optimizer = " + t + ": must be one of oc, mma, ccsaq");
}

void validate(const SimpOptions& o) {
  require(std::isfinite(o.volfrac) && o.volfrac > 0 && o.volfrac <= 1, "volfrac", o.volfrac, "", "must be in (0, 1]");
  require(std::isfinite(o.penal) && o.penal >= 1, "penal", o.penal, "", "must be >= 1");
  require(std::isfinite(o.rmin) && o.rmin > 0, "rmin", o.rmin, "elements", "must be > 0");
  require(o.max_iterations >= 0, "max-iter", o.max_iterations, "", "must be >= 0 (0 analyses the initial design)");
  require(std::isfinite(o.tolx) && o.tolx > 0, "tolx", o.tolx, "", "must be > 0");
  require(std::isfinite(o.move) && o.move > 0 && o.move <= 1, "move", o.move, "", "must be in (0, 1]");
  require(std::isfinite(o.beta_initial) && o.beta_initial > 0, "beta_initial", o.beta_initial, "", "must be > 0");
  require(std::isfinite(o.beta_max) && o.beta_max >= o.beta_initial, "beta_max", o.beta_max, "",
          "must be >= beta_initial");
  require(o.beta_interval >= 1, "beta_interval", o.beta_interval, "", "must be >= 1");
  require(std::isfinite(o.solver.rtol_early) && o.solver.rtol_early >= 0 && o.solver.rtol_early < 1, "rtol_early",
          o.solver.rtol_early, "", "must be in [0, 1) (0: every solve at the solver's rtol)");
  if (!o.build_direction.empty() && o.filter != FilterKind::density && o.filter != FilterKind::heaviside)
    throw InputError("--build-dir " + o.build_direction + ": the overhang filter needs --filter density or heaviside, not " +
                     to_string(o.filter));
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// PRE. Everything built once per run (top88's lines before the loop): element matrix, edofMat,
// loads and supports, filter, solver with its symbolic factorization.
class SimpModel {
 public:
  // keep_solver: describe the solver for release_solver() (its grid, element stiffness, supports).
  SimpModel(const Problem& p, const SimpOptions& o, bool keep_solver = false)
      : g_(p.grid), opt_(o), filter_(p.grid, o.rmin) {
    E0_ = p.material.youngs_modulus;
    Emin_ = p.material.emin_ratio * E0_;
    // The element-dof table only for the direct solver's assembly (mgcg and the energies below
    // compute an element's dofs from the grid: 96 bytes per hex8 element less).
    if (resolve_solver_kind(g_, o.solver.kind) == SolverKind::direct) edof_ = element_dofs(g_);
    KE_ = unit_element_stiffness(g_, p.material.poisson_ratio, p.material.thickness);
    {
      // The loads: dense for the direct solver, sparse for multigrid (which reads the entries
      // directly: no dense dof_count x cases matrix, 0.4 GB per case at 16M elements).
      Eigen::MatrixXd F = load_matrix(p);
      cases_ = F.cols();
      if (resolve_solver_kind(g_, o.solver.kind) == SolverKind::mgcg) Fs_ = F.sparseView();
      else F_ = std::move(F);
    }
    const std::vector<char> fixed = fixed_dofs(p);
    passive_ = passive_elements(p);
    const Eigen::Index nel = g_.element_count();
    active_.assign(static_cast<std::size_t>(nel), 1);
    for (Eigen::Index e = 0; e < nel; ++e) {
      if (passive_[static_cast<std::size_t>(e)] != 0) active_[static_cast<std::size_t>(e)] = 0;
      if (passive_[static_cast<std::size_t>(e)] > 0) ++n_solid_;
    }
    n_active_ = nel - 0;
    for (char a : active_) n_active_ -= a ? 0 : 1;
    weights_.resize(static_cast<Eigen::Index>(p.load_cases.size()));
    for (std::size_t l = 0; l < p.load_cases.size(); ++l) weights_[static_cast<Eigen::Index>(l)] = p.load_cases[l].weight;
    // Volume as a linear function of x: dv . x + volume_offset (see oc_update.hpp).
    if (uses_density_filter()) {
      Eigen::VectorXd act(nel);
      for (Eigen::Index e = 0; e < nel; ++e) act[e] = active_[static_cast<std::size_t>(e)] ? 1.0 : 0.0;
      filter_.apply_transpose(act, dv_);
      volume_offset_ = static_cast<double>(n_solid_);
    } else {
      dv_ = Eigen::VectorXd::Ones(nel);
      volume_offset_ = 0.0;
    }
    if (!o.build_direction.empty()) {
      int axis = 1;
      bool positive = true;
      parse_build_direction(o.build_direction, g_, axis, positive);
      am_ = std::make_unique<AmFilter>(g_, axis, positive);
    }
    solver_ = make_linear_solver(g_, edof_, KE_, fixed, o.solver);
    if (keep_solver) kept_.describe(g_, KE_, fixed);
    U_ = Eigen::MatrixXd::Zero(g_.dof_count(), cases_);
    if (cases_ > 1) ce_.resize(nel);  // one case: the energies go into dc itself (analyse)
    if (o.filter == FilterKind::heaviside) xt_.resize(nel);  // the projection's input only
  }

  // Hands the solver and the last displacements to `out` (run_simp's keep); the model cannot
  // analyse after this.
  void release_solver(ReusableSolver& out) {
    out = std::move(kept_);
    out.solver = std::move(solver_);
    out.U = std::move(U_);
  }

  // Two element work vectors, shared by the steps of an iteration in turn (each is dead between
  // steps): the moduli in analyse, the filter's output in chain, the OC bounds in update
  // (issue 28: at 16M elements an element vector is 128 MB).
  Eigen::VectorXd& work_a() { return wa_; }
  Eigen::VectorXd& work_b() { return wb_; }

  bool uses_density_filter() const {
    return opt_.filter == FilterKind::density || opt_.filter == FilterKind::heaviside;
  }
  Eigen::Index n_active() const { return n_active_; }
  Eigen::Index n_solid() const { return n_solid_; }
  const std::vector<char>& active() const { return active_; }
  const std::vector<signed char>& passive() const { return passive_; }
  const Eigen::VectorXd& dv() const { return dv_; }
  double volume_offset() const { return volume_offset_; }
  const char* solver_name() const { return solver_->name(); }
  int last_linear_iterations() const { return last_lin_; }
  void set_linear_rtol(double rtol) { solver_->set_rtol(rtol); }
  double eta() const { return eta_; }
  bool has_am_filter() const { return am_ != nullptr; }

  // The starting design: uniform over the design elements so that the volume is volfrac
  // (top99neo's rule; equal to top88's x = volfrac when nothing is passive).
  Eigen::VectorXd initial_design() const {
    const Eigen::Index nel = g_.element_count();
    const double x0 = initial_design_value(opt_, static_cast<double>(nel), static_cast<double>(n_solid_),
                                           static_cast<double>(n_active_));
    Eigen::VectorXd x(nel);
    for (Eigen::Index e = 0; e < nel; ++e) {
      const signed char s = passive_[static_cast<std::size_t>(e)];
      x[e] = s > 0 ? 1.0 : (s < 0 ? 0.0 : x0);
    }
    return x;
  }

  // 1) Physical densities from the design variables: filter, projection, passive values.
  void physical(const Eigen::VectorXd& x, double beta, Eigen::VectorXd& xPhys) {
    switch (opt_.filter) {
      case FilterKind::none:
      case FilterKind::sensitivity: xPhys = x; break;
      case FilterKind::density: filter_.apply(x, xPhys); break;
      case FilterKind::heaviside:
        filter_.apply(x, xt_);
        xPhys = xt_;
        eta_ = project_volume_preserving(xt_, active_, beta, xPhys);
        break;
    }
    if (am_) {  // overhang control: the printed density of the (passive-completed) blueprint
      set_passive(xPhys);
      am_->apply(Eigen::VectorXd(xPhys), xPhys);
    }
    set_passive(xPhys);
  }

  void set_passive(Eigen::VectorXd& xPhys) const {
    for (Eigen::Index e = 0; e < xPhys.size(); ++e) {
      const signed char s = passive_[static_cast<std::size_t>(e)];
      if (s) xPhys[e] = s > 0 ? 1.0 : 0.0;
    }
  }

  // 2) FE analysis and 3) objective and sensitivity with respect to xPhys (top88's ce, c, dc).
  double analyse(const Eigen::VectorXd& xPhys, Eigen::VectorXd& dc) {
    const Eigen::Index nel = xPhys.size();
    const double p = opt_.penal;
    Eigen::VectorXd& E = wa_;  // the moduli (a work vector: dead after this step)
    E.resize(nel);
    for (Eigen::Index e = 0; e < nel; ++e) E[e] = Emin_ + std::pow(xPhys[e], p) * (E0_ - Emin_);
    const LinearSolveStats st = Fs_.cols() > 0 ? solver_->solve_sparse(E, Fs_, U_) : solver_->solve(E, F_, U_);
    last_lin_ = st.iterations;
    if (!st.converged)
      notes_.push_back("linear solver did not reach its tolerance in an iteration (relative residual " +
                       std::to_string(st.relative_residual) + ")");
    double c = 0.0;
    if (cases_ == 1) {
      // One case: the energies go into dc, then each entry becomes its sensitivity (0 - the
      // same product as the loop below: the same bits, without an element vector for ce).
      dc.resize(nel);
      element_energies(g_, KE_, U_.col(0), dc);
      const double w = weights_[0];
      c += w * E.dot(dc);
      for (Eigen::Index e = 0; e < nel; ++e) dc[e] = 0.0 - w * p * (E0_ - Emin_) * std::pow(xPhys[e], p - 1) * dc[e];
      return ensure_finite(c, "topology optimization", "compliance");
    }
    dc.setZero(nel);
    // x^(p-1) once for all the cases (a work vector: dead after this step; the same products as
    // with pow in the loop below, so the same bits).
    Eigen::VectorXd& xp1 = wb_;
    xp1.resize(nel);
    for (Eigen::Index e = 0; e < nel; ++e) xp1[e] = std::pow(xPhys[e], p - 1);
    for (Eigen::Index l = 0; l < cases_; ++l) {
      element_energies(g_, KE_, U_.col(l), ce_);
      const double w = weights_[l];
      c += w * E.dot(ce_);
      for (Eigen::Index e = 0; e < nel; ++e) dc[e] -= w * p * (E0_ - Emin_) * xp1[e] * ce_[e];
    }
    return ensure_finite(c, "topology optimization", "compliance");
  }

  // 4) Filtering and modification of sensitivities: d/dxPhys -> d/dx (or the heuristic filter).
  void chain(const Eigen::VectorXd& x, double beta, Eigen::VectorXd& dc) {
    const Eigen::Index nel = dc.size();
    Eigen::VectorXd& tmp = wa_;  // (analyse's moduli are dead here)
    tmp.resize(nel);
    if (am_) {  // through the AM filter first (passive entries are held, so carry nothing)
      for (Eigen::Index e = 0; e < nel; ++e)
        if (passive_[static_cast<std::size_t>(e)]) dc[e] = 0.0;
      am_->chain(dc, tmp);
      dc.swap(tmp);
      for (Eigen::Index e = 0; e < nel; ++e)
        if (passive_[static_cast<std::size_t>(e)]) dc[e] = 0.0;
    }
    switch (opt_.filter) {
      case FilterKind::none: break;
      case FilterKind::sensitivity:
        filter_.sensitivity_filter_in_place(x, dc, tmp);
        break;
      case FilterKind::density:
        for (Eigen::Index e = 0; e < nel; ++e)
          if (!active_[static_cast<std::size_t>(e)]) dc[e] = 0.0;
        filter_.apply_transpose_in_place(dc, tmp);
        break;
      case FilterKind::heaviside:
        projection_chain_rule(xt_, active_, beta, eta_, dc, tmp);
        filter_.apply_transpose_in_place(tmp, dc);
        dc.swap(tmp);
        break;
    }
    for (Eigen::Index e = 0; e < nel; ++e)
      if (!active_[static_cast<std::size_t>(e)]) dc[e] = 0.0;
  }

  std::vector<std::string> take_notes() { return std::move(notes_); }

 private:
  Grid g_;
  SimpOptions opt_;
  double E0_ = NAN, Emin_ = NAN;
  ElementDofs edof_;
  Eigen::MatrixXd KE_, F_, U_;  // F_: the loads for the direct solver (else Fs_)
  Eigen::SparseMatrix<double> Fs_;  // the loads for multigrid
  Eigen::Index cases_ = 0;
  std::vector<signed char> passive_;
  std::vector<char> active_;
  Eigen::Index n_solid_ = 0, n_active_ = 0;
  Eigen::VectorXd weights_;
  NeighbourhoodFilter filter_;
  Eigen::VectorXd dv_;
  double volume_offset_ = 0.0;
  std::unique_ptr<LinearSolver> solver_;
  ReusableSolver kept_;  // what the solver was built for (keep_solver)
  std::unique_ptr<AmFilter> am_;
  Eigen::VectorXd ce_, xt_, wa_, wb_;
  double eta_ = 0.5;
  int last_lin_ = 0;
  std::vector<std::string> notes_;
};

double max_change(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() ? (a - b).cwiseAbs().maxCoeff() : 0.0;
}

// The loop's steps on one process: SimpModel on the design x and densities xPhys (the caller's).
class LocalSteps final : public SimpSteps {
 public:
  LocalSteps(SimpModel& m, const SimpOptions& o, Eigen::VectorXd& x, Eigen::VectorXd& xPhys)
      : m_(m), x_(x), xPhys_(xPhys), vol_target_(o.volfrac * static_cast<double>(x.size())) {
    oc_.move = o.move;
  }
  double analyse() override { return m_.analyse(xPhys_, dc_); }
  void chain(double beta) override { m_.chain(x_, beta, dc_); }
  double update() override {  // in place: x_ becomes the new design, dc_ is consumed
    double change = 0.0;
    oc_update_in_place(x_, dc_, m_.dv(), m_.active(), m_.volume_offset(), vol_target_, oc_, m_.work_a(),
                       m_.work_b(), change);
    return change;
  }
  void physical(double beta) override { m_.physical(x_, beta, xPhys_); }
  double mean_density() override { return xPhys_.mean(); }
  int linear_iterations() const override { return m_.last_linear_iterations(); }
  void set_linear_rtol(double rtol) override { m_.set_linear_rtol(rtol); }
  const Eigen::VectorXd& dc() const { return dc_; }

 private:
  SimpModel& m_;
  Eigen::VectorXd &x_, &xPhys_;
  Eigen::VectorXd dc_;
  double vol_target_ = 0;
  OcSettings oc_;
};

// Appends one line to the history (and tells the caller).
void log_iteration(SimpResult& r, const IterationCallback& on_iteration, SimpSteps& m, int loop, double c,
                   double change, double beta, double seconds) {
  IterationRecord it;
  it.iteration = loop;
  it.compliance = c;
  it.volume_fraction = m.mean_density();
  it.change = change;
  it.beta = beta;
  it.seconds = seconds;
  it.linear_iterations = m.linear_iterations();
  r.history.push_back(it);
  if (on_iteration) on_iteration(it);
}

}  // namespace

double initial_design_value(const SimpOptions& o, double nel, double n_solid, double n_active) {
  if (n_solid == 0 && n_active == nel) return o.volfrac;
  const double target = o.volfrac * nel - n_solid;
  return n_active > 0 ? std::clamp(target / n_active, 0.0, 1.0) : 0.0;
}

double run_oc_loop(SimpSteps& m, const SimpOptions& options, double beta, const IterationCallback& on_iteration,
                   SimpResult& r) {
  const bool heaviside = options.filter == FilterKind::heaviside;
  const double rtol = options.solver.rtol, rtol_early = options.solver.rtol_early;
  const bool loose_allowed = rtol_early > rtol;
  bool last_loose = false;  // the last analysis was at rtol_early
  int loop = 0, loop_beta = 0;
  double change = 1.0;
  // START ITERATION (top88's while loop).
  for (;;) {
    const bool done = change <= options.tolx && (!heaviside || beta >= options.beta_max);
    if (done && !last_loose) { r.converged = true; r.stop_reason = "change <= tolx"; break; }
    if (loop >= options.max_iterations) { r.stop_reason = "max_iterations"; break; }
    const Clock::time_point t_it = Clock::now();
    ++loop;
    ++loop_beta;
    if (loose_allowed) {
      const bool loose = !done && loop < options.max_iterations && change > 2 * options.tolx;
      if (loose != last_loose || loop == 1) m.set_linear_rtol(loose ? rtol_early : rtol);
      last_loose = loose;
    }
    // 1-3) FE analysis, objective and sensitivities w.r.t. xPhys.
    const double c = m.analyse();
    // 4) Filtering / modification of sensitivities.
    m.chain(beta);
    // 5) OC update with bisection on the volume, then the new physical densities.
    change = m.update();
    m.physical(beta);
    // 6) Log, and beta continuation (top88 ft = 3's rule).
    log_iteration(r, on_iteration, m, loop, c, change, beta, since(t_it));
    if (heaviside && beta < options.beta_max && (loop_beta >= options.beta_interval || change <= options.tolx)) {
      beta = std::min(2 * beta, options.beta_max);
      loop_beta = 0;
      change = 1.0;
      m.physical(beta);
    }
  }
  if (loose_allowed && last_loose) m.set_linear_rtol(rtol);
  return beta;
}

void finish_loop(SimpSteps& m, double loop_seconds, SimpResult& r) {
  r.iterations = static_cast<int>(r.history.size());
  // max_iterations = 0: the initial design, analysed once.
  r.compliance = r.history.empty() ? m.analyse() : r.history.back().compliance;
  r.volume_fraction = m.mean_density();
  long linear_total = 0;
  for (const IterationRecord& it : r.history) linear_total += it.linear_iterations;
  r.seconds_per_iteration = r.iterations > 0 ? loop_seconds / r.iterations : 0.0;
  r.linear_iterations = r.iterations > 0 ? static_cast<double>(linear_total) / r.iterations : 0.0;
}

std::string method_note(const SimpOptions& o, double emin_ratio, const std::string& solver) {
  char b[512];
  std::snprintf(b, sizeof b, "modified SIMP, p = %g, Emin = %g E0; filter %s (rmin = %.4g elements); optimizer %s; solver %s",
                o.penal, emin_ratio, to_string(o.filter), o.rmin, to_string(o.optimizer), solver.c_str());
  return b;
}

void check_feasible(const Problem& p, const SimpOptions& o) {
  const std::vector<signed char> s = passive_elements(p);
  double solid = 0, active = 0;
  for (signed char v : s) {
    solid += v > 0;
    active += v == 0;
  }
  const double n = static_cast<double>(s.size());
  if (active == 0) throw InputError("problem '" + p.name + "': every element is passive; nothing to optimize");
  if (solid > o.volfrac * n)
    throw InputError("volfrac = " + std::to_string(o.volfrac) + ": the passive solid regions alone fill " +
                     std::to_string(solid / n) + " of the domain; raise volfrac or shrink the non-design regions");
}

SimpResult run_simp(const Problem& problem, const SimpOptions& options, const IterationCallback& on_iteration,
                    ReusableSolver* keep) {
  const Clock::time_point t_start = Clock::now();
  validate(problem);
  validate(options);
  const Grid& g = problem.grid;

  // Memory estimate before anything big is allocated.
  SimpResult r;
  const SolverKind kind = resolve_solver_kind(g, options.solver.kind);
  r.memory_estimate_bytes =
      estimate_memory_bytes(g, kind, static_cast<int>(problem.load_cases.size()), options.rmin);
  std::uint64_t limit = options.memory_limit_bytes;
  if (limit == 0) limit = static_cast<std::uint64_t>(0.8 * static_cast<double>(physical_memory_bytes()));
  if (limit > 0 && r.memory_estimate_bytes > limit)
    throw InputError("grid " + std::to_string(g.nelx) + " x " + std::to_string(g.nely) +
                     (g.is3d() ? " x " + std::to_string(g.nelz) : std::string()) + " with the " + to_string(kind) +
                     " solver needs about " + gib_text(r.memory_estimate_bytes) + " of memory; the limit is " +
                     gib_text(limit) + " (80 % of this machine's RAM). Use a coarser grid" +
                     (g.is3d() && kind == SolverKind::direct ? " or --solver mgcg" : "") + ".");

  check_feasible(problem, options);

  // PRE. Model built once.
  SimpModel m(problem, options, keep != nullptr);
  r.problem = problem.name;
  r.grid = g;
  r.thickness = g.is3d() ? NAN : problem.material.thickness;
  r.options = options;
  r.passive = m.passive();
  r.solver = m.solver_name();
  const double nel = static_cast<double>(g.element_count());
  const bool heaviside = options.filter == FilterKind::heaviside;

  // INIT. Design variables and physical densities (top88: x = volfrac, xPhys = x).
  double beta = heaviside ? options.beta_initial : NAN;
  Eigen::VectorXd x = m.initial_design();
  Eigen::VectorXd xPhys = x;
  if (heaviside || m.has_am_filter()) m.physical(x, beta, xPhys);  // (top88: xPhys = x)
  LocalSteps steps(m, options, x, xPhys);
  r.setup_seconds = since(t_start);
  const Clock::time_point t_loop = Clock::now();

  if (options.optimizer == OptimizerKind::oc) {
    beta = run_oc_loop(steps, options, beta, on_iteration, r);
  } else {
    // MMA / CCSAQ: NLopt calls the same steps 1-4 at every point it evaluates.
    const NloptAlgorithm alg = options.optimizer == OptimizerKind::mma ? NloptAlgorithm::mma : NloptAlgorithm::ccsaq;
    std::vector<Eigen::Index> act;
    for (Eigen::Index e = 0; e < x.size(); ++e)
      if (m.active()[static_cast<std::size_t>(e)]) act.push_back(e);
    const Eigen::Index na = static_cast<Eigen::Index>(act.size());
    Eigen::VectorXd xa(na), dva(na);
    double fixed_volume = m.volume_offset();
    for (Eigen::Index e = 0; e < x.size(); ++e)
      if (!m.active()[static_cast<std::size_t>(e)]) fixed_volume += m.dv()[e] * x[e];
    for (Eigen::Index q = 0; q < na; ++q) {
      xa[q] = x[act[static_cast<std::size_t>(q)]];
      dva[q] = m.dv()[act[static_cast<std::size_t>(q)]];
    }
    // Volume constraint in element counts (gradient entries of order 1, as Svanberg's scaling).
    const double rhs = options.volfrac * nel - fixed_volume;
    double c_scale = NAN;
    Eigen::VectorXd xa_prev = xa;
    bool stopped_by_change = false;
    int loop = 0;
    // Each call is one design iteration; "change" is measured from the previous evaluated point
    // (NLopt's inner trial points included), convergence by NLopt's xtol on accepted iterates.
    NloptObjective objective = [&](const Eigen::VectorXd& xv, Eigen::VectorXd& grad, bool& stop) {
      const Clock::time_point t_it = Clock::now();
      ++loop;
      for (Eigen::Index q = 0; q < na; ++q) x[act[static_cast<std::size_t>(q)]] = xv[q];
      steps.physical(beta);
      const double c = steps.analyse();
      steps.chain(beta);
      const Eigen::VectorXd& dc = steps.dc();
      // Objective scaled so that its largest first-iteration gradient entry is 1 (MMA's
      // conservative terms are then of the same order as the linear ones).
      if (!std::isfinite(c_scale)) {
        double gmax = 0;
        for (Eigen::Index q = 0; q < na; ++q) gmax = std::max(gmax, std::abs(dc[act[static_cast<std::size_t>(q)]]));
        c_scale = gmax > 0 ? gmax : (c > 0 ? c : 1.0);
      }
      grad.resize(na);
      for (Eigen::Index q = 0; q < na; ++q) grad[q] = dc[act[static_cast<std::size_t>(q)]] / c_scale;
      const double ch = loop == 1 ? 1.0 : max_change(xv, xa_prev);
      xa_prev = xv;
      log_iteration(r, on_iteration, steps, loop, c, ch, beta, since(t_it));
      if (loop >= options.max_iterations) stop = true;
      return c / c_scale;
    };
    for (;;) {
      stopped_by_change = false;
      const int budget = options.max_iterations - loop;
      if (budget <= 0) break;
      const bool last_stage = !heaviside || beta >= options.beta_max;
      const NloptRun run = run_nlopt(alg, xa, objective, dva, rhs,
                                     last_stage ? budget : std::min(budget, options.beta_interval), options.tolx);
      r.stop_reason = run.status;
      stopped_by_change = run.xtol_reached;
      if (run.failed) r.notes.push_back("NLopt stopped with: " + run.status);
      if (last_stage) break;
      beta = std::min(2 * beta, options.beta_max);
    }
    for (Eigen::Index q = 0; q < na; ++q) x[act[static_cast<std::size_t>(q)]] = xa[q];
    m.physical(x, beta, xPhys);
    r.converged = stopped_by_change;
    if (stopped_by_change) r.stop_reason = "change <= tolx";
    else if (loop >= options.max_iterations) r.stop_reason = "max_iterations";
  }

  // Results.
  finish_loop(steps, since(t_loop), r);
  if (keep) m.release_solver(*keep);
  r.xPhys = std::move(xPhys);
  const double element_volume = g.is3d() ? g.h * g.h * g.h : g.h * g.h * problem.material.thickness;
  r.solid_volume = r.xPhys.sum() * element_volume;
  r.notes = problem.notes;
  r.notes.push_back(method_note(options, problem.material.emin_ratio, r.solver));
  if (!options.build_direction.empty())
    r.notes.push_back("overhang control: Langelaar's AM filter (Struct Multidisc Optim 55:871-883, 2017), build "
                      "direction " + options.build_direction + ", 45 degree self-supporting angle; volume limit on the blueprint");
  if (heaviside)
    r.notes.push_back("heaviside: tanh projection with volume-preserving threshold (last eta = " +
                      std::to_string(m.eta()) + "), beta " + std::to_string(options.beta_initial) + " -> " +
                      std::to_string(beta));
  for (std::string& n : m.take_notes()) r.notes.push_back(std::move(n));
  r.seconds = since(t_start);
  return r;
}

ComplianceEvaluation evaluate_compliance(const Problem& problem, const SimpOptions& options, const Eigen::VectorXd& x,
                                         double beta) {
  validate(problem);
  validate(options);
  if (x.size() != problem.grid.element_count())
    throw InputError("evaluate_compliance: x has " + std::to_string(x.size()) + " entries, expected " +
                     std::to_string(problem.grid.element_count()));
  SimpModel m(problem, options);
  ComplianceEvaluation ev;
  Eigen::VectorXd xv = x;
  for (Eigen::Index e = 0; e < xv.size(); ++e) {
    const signed char s = m.passive()[static_cast<std::size_t>(e)];
    if (s) xv[e] = s > 0 ? 1.0 : 0.0;
  }
  m.physical(xv, beta, ev.xPhys);
  Eigen::VectorXd dc;
  ev.compliance = m.analyse(ev.xPhys, dc);
  ev.volume_fraction = ev.xPhys.mean();
  if (options.filter == FilterKind::sensitivity) {
    ev.dc_filtered = dc;
    m.chain(xv, beta, ev.dc_filtered);
    for (Eigen::Index e = 0; e < dc.size(); ++e)
      if (!m.active()[static_cast<std::size_t>(e)]) dc[e] = 0.0;
    ev.dc_dx = dc;
  } else {
    m.chain(xv, beta, dc);
    ev.dc_dx = dc;
  }
  ev.dv_dx = m.dv();
  for (Eigen::Index e = 0; e < ev.dv_dx.size(); ++e)
    if (!m.active()[static_cast<std::size_t>(e)]) ev.dv_dx[e] = 0.0;
  return ev;
}

std::vector<double> densities_xyz(const Grid& g, const Eigen::VectorXd& xPhys) {
  const int nz = g.is3d() ? g.nelz : 1;
  std::vector<double> out(static_cast<std::size_t>(g.element_count()));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < g.nely; ++j)
      for (int i = 0; i < g.nelx; ++i)
        out[static_cast<std::size_t>(i) + static_cast<std::size_t>(g.nelx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(g.nely) * k)] =
            xPhys[g.element(i, j, k)];
  return out;
}

nlohmann::json to_json(const SimpResult& r) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j;
  j["problem"] = r.problem;
  j["dimension"] = r.grid.dim();
  j["nelx"] = r.grid.nelx;
  j["nely"] = r.grid.nely;
  if (r.grid.is3d()) j["nelz"] = r.grid.nelz;
  j["elements"] = r.grid.element_count();
  j["element_size_mm"] = r.grid.h * 1e3;
  if (!r.grid.is3d()) j["thickness_mm"] = num(r.thickness * 1e3);
  j["volfrac"] = r.options.volfrac;
  j["penal"] = r.options.penal;
  j["rmin"] = r.options.rmin;
  j["filter"] = to_string(r.options.filter);
  j["optimizer"] = to_string(r.options.optimizer);
  j["solver"] = r.solver;
  j["compliance"] = num(r.compliance);
  j["compliance_unit"] = "J";
  j["iterations"] = r.iterations;
  j["volume_fraction"] = num(r.volume_fraction);
  j["solid_volume_mm3"] = num(r.solid_volume * 1e9);
  j["converged"] = r.converged;
  j["stop_reason"] = r.stop_reason;
  j["seconds"] = num(r.seconds);
  j["seconds_per_iteration"] = num(r.seconds_per_iteration);
  j["setup_seconds"] = num(r.setup_seconds);
  j["linear_iterations"] = r.linear_iterations;
  j["memory_estimate_bytes"] = r.memory_estimate_bytes;
  json h = json::array();
  for (const IterationRecord& it : r.history) {
    json e;
    e["iteration"] = it.iteration;
    e["compliance"] = num(it.compliance);
    e["volume_fraction"] = num(it.volume_fraction);
    e["change"] = num(it.change);
    e["seconds"] = num(it.seconds);
    if (std::isfinite(it.beta)) e["beta"] = it.beta;
    e["linear_iterations"] = it.linear_iterations;
    h.push_back(e);
  }
  j["history"] = h;
  j["notes"] = r.notes;
  return j;
}

}  // namespace blue::topopt
