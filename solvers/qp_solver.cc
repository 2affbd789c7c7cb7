#include "solvers/qp_solver.h"

namespace braver {

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kNumericalError: return "numerical_error";
    case QpStatus::kInvalidProblem: return "invalid_problem";
  }
  return "unknown";
}

}  // namespace braver
