#include "solvers/ipopt_qp_solver.h"

#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace braver {
namespace {

// Ipopt treats bounds at or beyond +-1e19 (nlp_lower/upper_bound_inf) as absent.
constexpr double kIpoptInfinity = 1e20;

double ToIpoptBound(double b) {
  if (b == std::numeric_limits<double>::infinity()) return kIpoptInfinity;
  if (b == -std::numeric_limits<double>::infinity()) return -kIpoptInfinity;
  return b;
}

// The QP as an Ipopt NLP: f(x) = 1/2 x'Hx + g'x, g(x) = [A_eq; A_in] x. Holds a pointer to the
// problem for the duration of one OptimizeTNLP() call and receives the solution.
class QpTnlp final : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  void Set(const QpProblem* problem) { p_ = problem; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_->num_variables();
    m = p_->num_equalities() + p_->num_inequalities();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -kIpoptInfinity;
      x_u[i] = kIpoptInfinity;
    }
    const int n_eq = p_->num_equalities();
    for (int i = 0; i < n_eq; ++i) g_l[i] = g_u[i] = p_->b_eq(i);
    for (int i = 0; i < p_->num_inequalities(); ++i) {
      g_l[n_eq + i] = ToIpoptBound(p_->lower(i));
      g_u[n_eq + i] = ToIpoptBound(p_->upper(i));
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                          Number* z_U, Index m, bool init_lambda, Number* lambda) override {
    if (init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    obj_value = 0.5 * xv.dot(p_->H * xv) + p_->g.dot(xv);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = p_->H * xv + p_->g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const int n_eq = p_->num_equalities(), n_in = p_->num_inequalities();
    Eigen::Map<Eigen::VectorXd> gv(g, m);
    if (n_eq > 0) gv.head(n_eq) = p_->A_eq * xv;
    if (n_in > 0) gv.tail(n_in) = p_->A_in * xv;
    return true;
  }

  // Dense, row-major: entry k is (k / n, k % n).
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override {
    const int n_eq = p_->num_equalities();
    for (Index row = 0; row < m; ++row) {
      for (Index col = 0; col < n; ++col) {
        const Index k = row * n + col;
        if (values == nullptr) {
          iRow[k] = row;
          jCol[k] = col;
        } else {
          values[k] = row < n_eq ? p_->A_eq(row, col) : p_->A_in(row - n_eq, col);
        }
      }
    }
    return true;
  }

  // Lower triangle of obj_factor * H, row by row; the constraints are linear.
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
              const Number* lambda, bool new_lambda, Index nele_hess, Index* iRow, Index* jCol,
              Number* values) override {
    Index k = 0;
    for (Index row = 0; row < n; ++row) {
      for (Index col = 0; col <= row; ++col, ++k) {
        if (values == nullptr) {
          iRow[k] = row;
          jCol[k] = col;
        } else {
          values[k] = obj_factor * p_->H(row, col);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                         const Number* z_L, const Number* z_U, Index m, const Number* g,
                         const Number* lambda, Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

 private:
  const QpProblem* p_ = nullptr;
  Eigen::VectorXd x_, lambda_;
};

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    default: return "an internal error or exception";
  }
}

QpStatus MapStatus(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return QpStatus::kSolved;
    case Ipopt::Infeasible_Problem_Detected:
      return QpStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return QpStatus::kMaxIterations;
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Option:
      return QpStatus::kInvalidProblem;
    default:
      return QpStatus::kNumericalError;
  }
}

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> tnlp;
  bool initialized = false;
};

IpoptQpSolver::IpoptQpSolver() : IpoptQpSolver(Options{}) {}

IpoptQpSolver::IpoptQpSolver(const Options& options) : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  impl_->tnlp = new QpTnlp();
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");
  o.SetNumericValue("tol", options.tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  // Ipopt relaxes every bound by 1e-8 max(1, |bound|) by default, which shows as ~1e-7
  // violations of the QP's rows; the exact bounds are wanted here.
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  impl_->initialized = impl_->app->Initialize() == Ipopt::Solve_Succeeded;
}

IpoptQpSolver::~IpoptQpSolver() = default;

QpStatus IpoptQpSolver::Solve(const QpProblem& problem, Eigen::VectorXd* x) {
  stats_ = QpSolveStats{};
  message_.clear();
  if (x == nullptr) {
    message_ = "IpoptQpSolver::Solve: x is null";
    return stats_.status = QpStatus::kInvalidProblem;
  }
  if (!problem.IsValid(&message_)) return stats_.status = QpStatus::kInvalidProblem;
  if (!impl_->initialized) {
    message_ = "IpoptQpSolver: IpoptApplication::Initialize() failed";
    return stats_.status = QpStatus::kNumericalError;
  }
  impl_->tnlp->Set(&problem);
  Ipopt::ApplicationReturnStatus ipopt_status = Ipopt::Internal_Error;
  try {
    ipopt_status = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(impl_->tnlp)));
  } catch (const std::exception& e) {
    message_ = std::string("IpoptQpSolver: exception from Ipopt: ") + e.what();
    impl_->tnlp->Set(nullptr);
    return stats_.status = QpStatus::kNumericalError;
  }
  impl_->tnlp->Set(nullptr);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> s = impl_->app->Statistics(); Ipopt::IsValid(s)) {
    stats_.iterations = s->IterationCount();
  }
  QpStatus status = MapStatus(ipopt_status);
  const Eigen::VectorXd& xs = impl_->tnlp->x();
  if (status == QpStatus::kSolved && (xs.size() != problem.num_variables() || !xs.allFinite())) {
    status = QpStatus::kNumericalError;
  }
  stats_.status = status;
  if (status != QpStatus::kSolved) {
    message_ = std::string("IpoptQpSolver: Ipopt returned ") + IpoptStatusName(ipopt_status) +
               ", reported as " + ToString(status);
    return status;
  }
  const int n_eq = problem.num_equalities();
  dual_eq_ = -impl_->tnlp->lambda().head(n_eq);
  dual_in_ = -impl_->tnlp->lambda().tail(problem.num_inequalities());
  stats_.objective = 0.5 * xs.dot(problem.H * xs) + problem.g.dot(xs);
  *x = xs;
  return status;
}

}  // namespace braver
