#pragma once
// The pressure equation's PCG for small systems in one kernel launch, either in a single block of
// 1024 threads or across a cooperative grid of such blocks (cudaLaunchCooperativeKernel,
// grid.sync between phases), the same kernel code for both: the whole solve (initial residual,
// iterations, final residual) costs one launch and one read-back instead of six launches per
// iteration (CudaPressureSolver's multi-kernel path is launch-bound there: issue 4). The single
// block streams the whole matrix through one SM every iteration; the grid spreads it over up to
// one block per SM, at the price of a grid barrier (rather than __syncthreads) per reduction.
// Two barriers an iteration in both forms (the direction update is folded into the product:
// SingleBlockPcg.cu). The algorithm, the preconditioner, the warm start, the stopping rule and the
// report are those of CudaPressureSolver::solve() and of Eigen's ConjugateGradient
// (CpuPressureSolver.cpp):
//   |b| = 0: x = 0, no iteration; initial residual |b - A x0|/|b| <= tol: no iteration;
//   tol = max(tolerance, relTol * initial residual); stop when |r|^2 < max(tol^2 |b|^2, DBL_MIN)
//   on the recursive residual (the iteration that converges is not counted) or after maxIter;
//   the final residual |b - A x|/|b| recomputed; converged when stopped by the rule and the final
//   residual is within tol (1 + 1e-6).
//   preconditioner diagonal (and DIC, not available on the GPU): Jacobi; none: identity.
// Only the summation order differs (block reductions here, and for the grid a second level over
// the blocks' partials; CUB's two-stage sums there), so the iteration counts agree with the other
// paths' to within rounding effects. Deterministic: the same input (and, for the grid, the same
// number of blocks) gives the same bits. Plain C++ header; the kernel is in SingleBlockPcg.cu.
#include "cuda/DeviceBuffer.hpp"
#include "mps/Backend.hpp"
#include "mps/MethodSettings.hpp"

#include <cstddef>

namespace mps::cuda {

// Systems of at most this many rows take the single-block path (CudaPressureSolver, automatic).
// Why 16384: one block runs on one SM, which reads the whole CSR matrix (12 bytes a nonzero) from
// L2 at every iteration; at ~30 nonzeros a row, 16k rows are ~6 MB an iteration, which at the
// order of 100 GB/s that one SM draws from L2 is ~60 us, against the ~27 us an iteration of the
// multi-kernel path costs when launch-bound. So above 16k rows the single block surely loses (and a
// thread owns more than 16 rows); the real break-even is likely lower, and this is the constant to
// tune with `mpsBench -gpuSmallSolver all` (bench/README.md).
constexpr int singleBlockPcgMaxRows = 16384;

// The system and the work vectors, device arrays: rowOffsets has rows + 1 entries, columns and
// values nonZeros, the rest rows. The solution holds the warm start on entry; the work vectors
// are overwritten. All distinct arrays.
struct SingleBlockPcgArrays {
  int rows = 0;
  int nonZeros = 0;
  const int* rowOffsets = nullptr;
  const int* columns = nullptr;
  const double* values = nullptr;
  const double* rightHandSide = nullptr;
  double* solution = nullptr;
  double* residual = nullptr;
  double* preconditioned = nullptr;  // z = M^-1 r
  double* direction = nullptr;       // p
  double* product = nullptr;         // A p
  double* inverseDiagonal = nullptr;
};

// What the kernel leaves for the host (written by its first thread at the end; read back once).
struct SingleBlockPcgOutcome {
  double initialResidual = 0.0;
  double finalResidual = 0.0;
  double tolerance = 0.0;  // max(tolerance, relTol * initial residual)
  int iterations = 0;      // when converged
  int converged = 0;       // stopped by |r|^2 < threshold
  int zeroRightHandSide = 0;
  int startConverged = 0;  // the warm start was within the tolerance: no iteration
};

class SingleBlockPcg {
 public:
  static constexpr int threads = 1024;  // a block
  // One block, or a cooperative grid of min(blocks resident at once, blocks that give every row
  // its group of lanes in one pass of the product) blocks.
  enum class Launch { singleBlock, cooperativeGrid };

  SingleBlockPcg();
  // Whether the device takes cooperative launches (cudaDevAttrCooperativeLaunch) of the kernel.
  bool cooperativeGridSupported() const { return cooperativeGrid_; }
  // Solves A x = b in one launch on the default stream and waits for it (one small copy back).
  // Launch::cooperativeGrid where !cooperativeGridSupported() throws.
  LinearSolveReport solve(const SingleBlockPcgArrays& system, const LinearSolverSettings& settings,
                          Launch launch = Launch::singleBlock);
  int lastBlocks() const { return lastBlocks_; }  // blocks of the last solve's launch (0: none)
  std::size_t memoryBytes() const { return outcome_.bytes() + spareDirection_.bytes() + partials_.bytes(); }

 private:
  DeviceBuffer<SingleBlockPcgOutcome> outcome_{"single-block PCG outcome"};
  PinnedBuffer<SingleBlockPcgOutcome> hostOutcome_{"single-block PCG outcome (host)"};
  DeviceBuffer<double> spareDirection_{"single-block PCG second direction"};
  DeviceBuffer<double> partials_{"cooperative PCG block partials"};
  int residentGridBlocks_[4] = {};  // for 4, 8, 16 and 32 lanes a row
  bool cooperativeGrid_ = false;
  int lastBlocks_ = 0;
};

}  // namespace mps::cuda
