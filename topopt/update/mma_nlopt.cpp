#include "topopt/update/mma_nlopt.hpp"

#include <nlopt.hpp>

#include <vector>

#include "core/input_error.hpp"

namespace blue::topopt {

namespace {

struct Context {
  const NloptObjective* objective;
  nlopt::opt* opt;
  Eigen::VectorXd x, grad;
  Eigen::VectorXd last_x;
  int evaluations = 0;
  const Eigen::VectorXd* dv;
  double rhs;
};

double objective_thunk(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  c->x = Eigen::Map<const Eigen::VectorXd>(x, n);
  bool stop = false;
  const double f = (*c->objective)(c->x, c->grad, stop);
  ++c->evaluations;
  c->last_x = c->x;
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = c->grad;
  if (stop) c->opt->force_stop();
  return f;
}

double constraint_thunk(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = *c->dv;
  return c->dv->dot(xv) - c->rhs;
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval reached";
    case nlopt::MAXTIME_REACHED: return "maxtime reached";
    case nlopt::FORCED_STOP: return "forced stop";
    default: return "failure";
  }
}

}  // namespace

NloptRun run_nlopt(NloptAlgorithm algorithm, Eigen::VectorXd& x, const NloptObjective& objective,
                   const Eigen::VectorXd& dv, double rhs, int max_evaluations, double xtol_abs) {
  require(max_evaluations >= 1, "max evaluations", max_evaluations, "", "must be >= 1");
  if (dv.size() != x.size()) throw InputError("run_nlopt: dv and x sizes differ");
  const unsigned n = static_cast<unsigned>(x.size());
  nlopt::opt opt(algorithm == NloptAlgorithm::mma ? nlopt::LD_MMA : nlopt::LD_CCSAQ, n);
  Context ctx{&objective, &opt, Eigen::VectorXd(n), Eigen::VectorXd(n), x, 0, &dv, rhs};
  opt.set_lower_bounds(0.0);
  opt.set_upper_bounds(1.0);
  opt.set_min_objective(objective_thunk, &ctx);
  opt.add_inequality_constraint(constraint_thunk, &ctx, 1e-9 * std::max(1.0, std::abs(rhs)));
  opt.set_maxeval(max_evaluations);
  if (xtol_abs > 0) opt.set_xtol_abs(xtol_abs);
  std::vector<double> xs(x.data(), x.data() + n);
  double fmin = 0;
  NloptRun run;
  try {
    const nlopt::result r = opt.optimize(xs, fmin);
    run.status = result_name(r);
    run.xtol_reached = r == nlopt::XTOL_REACHED;
  } catch (const nlopt::forced_stop&) {
    run.status = "forced stop";
  } catch (const nlopt::roundoff_limited&) {
    run.status = "roundoff limited";
  } catch (const std::exception& e) {
    run.status = std::string("NLopt error: ") + e.what();
    run.failed = true;
  }
  run.evaluations = ctx.evaluations;
  // The design that goes on is the last one analysed (its compliance is the last in the history).
  x = ctx.last_x;
  return run;
}

}  // namespace blue::topopt
