#include "cuda/CudaCheck.cuh"
#include "cuda/SingleBlockPcg.hpp"

#include <cfloat>
#include <cmath>

namespace mps::cuda {
namespace {

constexpr int threads = SingleBlockPcg::threads;
constexpr int lanesPerWarp = 32;  // (not CUDA's warpSize, which is no constant expression)
constexpr int warps = threads / lanesPerWarp;
constexpr unsigned fullMask = 0xffffffffu;
// blockSum's second stage: one warp's lanes hold one partial each.
static_assert(warps == lanesPerWarp, "the block reductions assume 32 warps of 32 threads");

struct Parameters {
  SingleBlockPcgArrays a;
  double tolerance;
  double relTol;
  int maxIter;
  bool identity;  // preconditioner none
  SingleBlockPcgOutcome* outcome;
};

// A butterfly over the warp: every lane ends with the same bits (each addition is of the same two
// values in the same order on every lane, and IEEE addition commutes).
__device__ double warpSum(double v) {
  for (int m = lanesPerWarp / 2; m >= 1; m >>= 1) v += __shfl_xor_sync(fullMask, v, m);
  return v;
}

// Sum over the block, the same bits in every thread (each warp sums the same 32 partials the same
// way), in a fixed order: deterministic. Every thread must call it. `slot` (32 doubles of shared
// memory) is read after the barrier inside, so it must not be written again before another
// __syncthreads: the kernel gives each reduction of a phase its own slot, and between two uses of a
// slot there is always at least one other barrier (see the kernel).
__device__ double blockSum(double v, double* slot) {
  v = warpSum(v);
  if (threadIdx.x % lanesPerWarp == 0) slot[threadIdx.x / lanesPerWarp] = v;
  __syncthreads();
  return warpSum(slot[threadIdx.x % lanesPerWarp]);
}

// Two sums for one barrier.
__device__ void blockSum2(double& a, double& b, double* slotA, double* slotB) {
  a = warpSum(a);
  b = warpSum(b);
  if (threadIdx.x % lanesPerWarp == 0) {
    slotA[threadIdx.x / lanesPerWarp] = a;
    slotB[threadIdx.x / lanesPerWarp] = b;
  }
  __syncthreads();
  a = warpSum(slotA[threadIdx.x % lanesPerWarp]);
  b = warpSum(slotB[threadIdx.x % lanesPerWarp]);
}

// (A x)_row for every row, `Lanes` consecutive lanes to a row (coalesced reads of the row's
// entries), calling use(row, value) on the row's first lane. Every thread must call it: the loop
// runs the same passes in every thread (its bound is uniform), so that all 32 lanes of each warp
// reach every shuffle. The matrix is not written during the solve and goes through L2 only
// (__ldcg), leaving L1 to the vectors; x may have been written by other threads of the block
// before the last barrier, so it is read with plain loads.
template <int Lanes, class Use>
__device__ void forEachRowProduct(const SingleBlockPcgArrays& a, const double* x, Use&& use) {
  static_assert(Lanes >= 1 && Lanes <= lanesPerWarp && lanesPerWarp % Lanes == 0, "lanes per row");
  constexpr int groups = threads / Lanes;
  const int lane = threadIdx.x % Lanes;
  const int group = threadIdx.x / Lanes;
  for (int base = 0; base < a.rows; base += groups) {
    const int row = base + group;
    double sum = 0.0;
    if (row < a.rows) {
      const int end = __ldcg(a.rowOffsets + row + 1);
      for (int k = __ldcg(a.rowOffsets + row) + lane; k < end; k += Lanes)
        sum += __ldcg(a.values + k) * x[__ldcg(a.columns + k)];
    }
    for (int m = Lanes / 2; m >= 1; m >>= 1) sum += __shfl_xor_sync(fullMask, sum, m, Lanes);
    if (lane == 0 && row < a.rows) use(row, sum);
  }
}

// Jacobi as Eigen's DiagonalPreconditioner (1 where the diagonal is missing or zero), identity
// for none: as CudaPressureSolver.cu's inverseDiagonalKernel.
__device__ double inverseDiagonal(const SingleBlockPcgArrays& a, int row, bool identity) {
  double inverse = 1.0;
  if (identity) return inverse;
  const int end = __ldcg(a.rowOffsets + row + 1);
  for (int k = __ldcg(a.rowOffsets + row); k < end; ++k) {
    const double v = __ldcg(a.values + k);
    if (__ldcg(a.columns + k) == row && v != 0.0) inverse = 1.0 / v;
  }
  return inverse;
}

// The whole solve in one block. Row ownership: the vector phases give thread t the rows t, t + 1024,
// ... (coalesced); the products give each row to a group of Lanes threads. A thread therefore reads
// vector entries another thread wrote in three places only, each after a barrier:
//   residual (initial product) and A p (each iteration's product), read by the owners after the
//   barrier of the reduction that follows the product; p and x, read by every group in the
//   products, after the barrier that ends an iteration (p) or a reduction's (x).
// Writes to p and x come after the barrier that ends the product that reads them (a reduction's).
// Shared memory: slot 0 for |b|^2, p.Ap and the final |r|^2; slot 1 |r|^2 and slot 2 r.z. Between
// two uses of one slot there is always another barrier (checked phase by phase in the comments).
// Every early exit depends on block sums only, which every thread holds with the same bits, so the
// whole block takes it together and no thread is left at a barrier.
template <int Lanes>
__global__ void __launch_bounds__(threads, 1) singleBlockPcgKernel(Parameters s) {
  __shared__ double sums[3][warps];
  const SingleBlockPcgArrays& a = s.a;
  const int n = a.rows;
  const int t = threadIdx.x;

  double bb = 0.0;
  for (int i = t; i < n; i += threads) bb += a.rightHandSide[i] * a.rightHandSide[i];
  bb = blockSum(bb, sums[0]);  // barrier 1 (slot 0)
  if (bb == 0.0) {
    for (int i = t; i < n; i += threads) a.solution[i] = 0.0;
    if (t == 0) {
      SingleBlockPcgOutcome o;
      o.zeroRightHandSide = 1;
      *s.outcome = o;
    }
    return;
  }
  const double bNorm = sqrt(bb);

  // r = b - A x0 (written by the row groups).
  double rr = 0.0;
  forEachRowProduct<Lanes>(a, a.solution, [&](int row, double ax) {
    const double ri = a.rightHandSide[row] - ax;
    a.residual[row] = ri;
    rr += ri * ri;
  });
  rr = blockSum(rr, sums[1]);  // barrier 2 (slot 1); after it the owners see r; slot 0 free again
  const double initialResidual = sqrt(rr) / bNorm;
  const double tolerance = fmax(s.tolerance, s.relTol * initialResidual);
  if (initialResidual <= tolerance) {
    if (t == 0) {
      SingleBlockPcgOutcome o;
      o.initialResidual = initialResidual;
      o.finalResidual = initialResidual;
      o.tolerance = tolerance;
      o.startConverged = 1;
      *s.outcome = o;
    }
    return;
  }
  const double threshold = fmax(tolerance * tolerance * bNorm * bNorm, DBL_MIN);

  // z = M^-1 r, p = z, r.z (owners).
  double rz = 0.0;
  for (int i = t; i < n; i += threads) {
    const double d = inverseDiagonal(a, i, s.identity);
    const double ri = a.residual[i];
    const double zi = d * ri;
    a.inverseDiagonal[i] = d;
    a.preconditioned[i] = zi;
    a.direction[i] = zi;
    rz += ri * zi;
  }
  rz = blockSum(rz, sums[2]);  // barrier 3 (slot 2): p visible to every group; slot 1 free again

  int iterations = 0;
  bool converged = false;
  for (int it = 0; it < s.maxIter; ++it) {
    // A p and p . A p (groups). p was last written before barrier 3 or the end of the last iteration.
    double pq = 0.0;
    forEachRowProduct<Lanes>(a, a.direction, [&](int row, double ap) {
      a.product[row] = ap;
      pq += a.direction[row] * ap;
    });
    // Barrier A (slot 0, last read right after barrier 1 or the last barrier A, with barrier 2 or B
    // since): A p visible to the owners; every group's reads of p and x are done.
    pq = blockSum(pq, sums[0]);
    const double alpha = rz / pq;

    // x += alpha p; r -= alpha A p; z = M^-1 r; r.r and r.z (owners).
    double rrNew = 0.0, rzNew = 0.0;
    for (int i = t; i < n; i += threads) {
      a.solution[i] += alpha * a.direction[i];
      const double ri = a.residual[i] - alpha * a.product[i];
      const double zi = a.inverseDiagonal[i] * ri;
      a.residual[i] = ri;
      a.preconditioned[i] = zi;
      rrNew += ri * ri;
      rzNew += ri * zi;
    }
    // Barrier B (slots 1 and 2, last read right after barriers 2 and 3 or after the last barrier B,
    // with barrier A, and C, since): x visible to every group (the final residual).
    blockSum2(rrNew, rzNew, sums[1], sums[2]);
    if (rrNew < threshold) {  // the same in every thread: the whole block leaves
      converged = true;
      iterations = it;
      break;
    }
    const double beta = rzNew / rz;
    rz = rzNew;
    for (int i = t; i < n; i += threads) a.direction[i] = a.preconditioned[i] + beta * a.direction[i];
    __syncthreads();  // barrier C: p visible to every group of the next product
  }

  // The final residual |b - A x|, recomputed. x was last written before barrier B (left after it)
  // or barrier C; slot 0 was last read right after barrier A (or, with maxIter 0, barrier 1), with
  // barrier B (or 2) since.
  double rf = 0.0;
  forEachRowProduct<Lanes>(a, a.solution, [&](int row, double ax) {
    const double ri = a.rightHandSide[row] - ax;
    rf += ri * ri;
  });
  rf = blockSum(rf, sums[0]);
  if (t == 0) {
    SingleBlockPcgOutcome o;
    o.initialResidual = initialResidual;
    o.finalResidual = sqrt(rf) / bNorm;
    o.tolerance = tolerance;
    o.iterations = iterations;
    o.converged = converged ? 1 : 0;
    *s.outcome = o;
  }
}

// Lanes to a row: about two to four nonzeros a lane, so that the lanes of a row are busy and their
// reads of the row are coalesced (the 2D pressure rows have ~13-30 nonzeros: 4 or 8 lanes).
int lanesFor(const SingleBlockPcgArrays& a) {
  const double perRow = static_cast<double>(a.nonZeros) / a.rows;
  if (perRow <= 12.0) return 4;
  if (perRow <= 48.0) return 8;
  if (perRow <= 96.0) return 16;
  return 32;
}

// The kernel needs under 1 KiB of shared memory: the rest of the SM's 256 KiB goes to L1, which
// then holds more of the vectors (the matrix bypasses it). A hint to the driver, set once.
template <int Lanes>
void preferL1() {
  MPS_CUDA_CHECK(cudaFuncSetAttribute(singleBlockPcgKernel<Lanes>, cudaFuncAttributePreferredSharedMemoryCarveout,
                                      static_cast<int>(cudaSharedmemCarveoutMaxL1)));
}

}  // namespace

SingleBlockPcg::SingleBlockPcg() {
  outcome_.resize(1);
  hostOutcome_.resize(1);
  preferL1<4>();
  preferL1<8>();
  preferL1<16>();
  preferL1<32>();
}

LinearSolveReport SingleBlockPcg::solve(const SingleBlockPcgArrays& system,
                                        const LinearSolverSettings& settings) {
  LinearSolveReport report;
  report.unknowns = system.rows;
  if (system.rows == 0) return report;
  const bool identity = settings.preconditioner == PreconditionerType::none;
  const Parameters p{system,           settings.tolerance, settings.relTol,
                     settings.maxIter, identity,           outcome_.data()};
  switch (lanesFor(system)) {
    case 4:
      singleBlockPcgKernel<4><<<1, threads>>>(p);
      MPS_KERNEL_CHECK(singleBlockPcgKernel<4>);
      break;
    case 8:
      singleBlockPcgKernel<8><<<1, threads>>>(p);
      MPS_KERNEL_CHECK(singleBlockPcgKernel<8>);
      break;
    case 16:
      singleBlockPcgKernel<16><<<1, threads>>>(p);
      MPS_KERNEL_CHECK(singleBlockPcgKernel<16>);
      break;
    default:
      singleBlockPcgKernel<32><<<1, threads>>>(p);
      MPS_KERNEL_CHECK(singleBlockPcgKernel<32>);
      break;
  }
  SingleBlockPcgOutcome& o = *hostOutcome_.data();
  MPS_CUDA_CHECK(cudaMemcpyAsync(&o, outcome_.data(), sizeof o, cudaMemcpyDeviceToHost));
  MPS_CUDA_CHECK(cudaStreamSynchronize(nullptr));

  if (o.zeroRightHandSide) return report;
  report.initialResidual = o.initialResidual;
  report.finalResidual = o.finalResidual;
  if (o.startConverged) return report;
  report.iterations = o.converged ? o.iterations : settings.maxIter;
  report.converged = o.converged && o.finalResidual <= o.tolerance * (1.0 + 1e-6);
  return report;
}

}  // namespace mps::cuda
