#include "fast_kernels.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <new>

namespace arisim::detail {
namespace {

// z = sum_i c[i] X[i]; z may be X[0] (as SUNDIALS allows).
int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  realtype* zd = NV_DATA_S(z);
  if (nvec < 1) return -1;
  const realtype* x0 = NV_DATA_S(X[0]);
  if (x0 == zd) {
    if (c[0] != 1.0)
      for (sunindextype j = 0; j < n; ++j) zd[j] *= c[0];
  } else {
    for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  }
  for (int i = 1; i < nvec; ++i) {
    const realtype* xi = NV_DATA_S(X[i]);
    const realtype ci = c[i];
    for (sunindextype j = 0; j < n; ++j) zd[j] += ci * xi[j];
  }
  return 0;
}

struct DenseContent {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  sunindextype last_flag = 0;
};

DenseContent& content(SUNLinearSolver S) { return *static_cast<DenseContent*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
int setup(SUNLinearSolver S, SUNMatrix A) {
  DenseContent& c = content(S);
  const Eigen::Index n = SUNDenseMatrix_Rows(A);
  // SUNDenseMatrix storage is column-major with leading dimension = rows
  c.lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(A), n, n));
  // a zero pivot: the recoverable failure SUNDIALS' dense solver reports (the
  // integrator retries with a smaller step)
  const auto& d = c.lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < n; ++i)
    if (d[i] == 0.0) return static_cast<int>(c.last_flag = SUNLS_LUFACT_FAIL);
  return static_cast<int>(c.last_flag = SUNLS_SUCCESS);
}
int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  DenseContent& c = content(S);
  const Eigen::Index n = NV_LENGTH_S(b);
  Eigen::Map<Eigen::VectorXd> xv(NV_DATA_S(x), n);
  xv = c.lu.solve(Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(b), n));
  return static_cast<int>(c.last_flag = SUNLS_SUCCESS);
}
sunindextype last_flag(SUNLinearSolver S) { return content(S).last_flag; }
int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<DenseContent*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

void use_fast_vector_ops(N_Vector v) { v->ops->nvlinearcombination = &linear_combination; }

SUNLinearSolver fast_dense_solver(N_Vector y, SUNMatrix A, SUNContext ctx) {
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != SUNDenseMatrix_Columns(A) ||
      SUNDenseMatrix_Rows(A) != NV_LENGTH_S(y))
    return nullptr;
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->content = new (std::nothrow) DenseContent;
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  S->ops->gettype = &get_type;
  S->ops->getid = &get_id;
  S->ops->initialize = &initialize;
  S->ops->setup = &setup;
  S->ops->solve = &solve;
  S->ops->lastflag = &last_flag;
  S->ops->free = &free_solver;
  return S;
}

}  // namespace arisim::detail
