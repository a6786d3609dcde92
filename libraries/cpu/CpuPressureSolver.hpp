#pragma once
// The pressure equation's linear solve on the CPU with Eigen: PCG (diagonal or incomplete-Cholesky
// preconditioner, or none) or BiCGStab, warm-started, with OpenFOAM-style residuals
// |b - Ax|_2 / |b|_2.
#include "mps/Backend.hpp"
#include "mps/MethodSettings.hpp"

#include <Eigen/SparseCore>

#include <vector>

namespace mps::cpu {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// Solves A x = b; x holds the warm start on entry and the solution on return.
LinearSolveReport solveLinearSystem(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    const LinearSolverSettings& settings);

}  // namespace mps::cpu
