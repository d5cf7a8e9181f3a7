// A SUNDIALS direct linear solver for dense matrices backed by Eigen's blocked, vectorised
// partial-pivoting LU. SUNDIALS' own dense LU (SUNLinSol_Dense) is unblocked: on the plant's
// 111 x 111 Newton matrix it took about 1 ms per factorisation and 25 us per solve, most of
// the integration time (tests/benchmarks/plant_benchmark.cpp).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace vh {

// A solver for n x n SUNDenseMatrix systems; free it with SUNLinSolFree. All its storage is
// allocated here, none in setup or solve. Returns nullptr if SUNDIALS cannot allocate.
SUNLinearSolver makeEigenDenseLinearSolver(SUNContext context, int n);

}  // namespace vh
