// Optimised replacements for the SUNDIALS kernels the integrators spend their
// time in.  Debian's static SUNDIALS archives (the ones this library must
// link, stack-notes trap 2) are compiled without optimisation (-O0: every
// loop index lives on the stack), so N_VLinearCombination_Serial (the
// Nordsieck interpolation behind CVodeGetDky and the predictor) and the
// dense LU (SUNDlsMat_denseGETRF/GETRS) took about 30 % of a baseline_aris
// run (docs/performance.md).  Both are replaced through SUNDIALS' own
// extension points: a vector operation in the N_Vector ops table (clones
// inherit it) and a custom SUNLinearSolver; the arithmetic is the same.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>

namespace arisim::detail {

// Installs the optimised N_VLinearCombination on v (and so on its clones).
void use_fast_vector_ops(N_Vector v);

// A direct dense solver for SUNDenseMatrix systems: LU with partial pivoting
// (Eigen), factorised in setup, back-substituted in solve.  NULL on failure.
SUNLinearSolver fast_dense_solver(N_Vector y, SUNMatrix A, SUNContext ctx);

}  // namespace arisim::detail
