#include "cuda/CudaCheck.cuh"
#include "cuda/CudaPressureSolver.hpp"

#include <cub/block/block_reduce.cuh>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iostream>

namespace mps::cuda {

// The iteration's scalars, kept on the device so that no step of the loop waits for the host.
struct SolverScalars {
  double rz = 0.0;         // r . z
  double alpha = 0.0;
  double beta = 0.0;
  double rr = 0.0;         // r . r of the recursive residual
  double threshold = 0.0;  // tol^2 |b|^2, as Eigen's ConjugateGradient
  double sum = 0.0;        // the last plain reduction (|b|^2, |r|^2)
  int done = 0;
  int iterations = 0;
};

namespace {

constexpr int maxReductionBlocks = 1024;

int reductionBlocks(int n) { return std::max(1, std::min(maxReductionBlocks, blocksFor(n))); }

using BlockSum = cub::BlockReduce<double, blockSize>;

// Partial sums of a . b, one per block, over a grid-stride loop (fixed block count, so that the
// second stage is one block; the two-stage sum is deterministic, unlike atomics).
__global__ void productPartialsKernel(int n, const double* a, const double* b, const SolverScalars* skipWhenDone,
                                      double* partials) {
  if (skipWhenDone && skipWhenDone->done) return;
  __shared__ typename BlockSum::TempStorage storage;
  double s = 0.0;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) s += a[i] * b[i];
  const double total = BlockSum(storage).Sum(s);
  if (threadIdx.x == 0) partials[blockIdx.x] = total;
}

__device__ double sumOfPartials(const double* partials, int count) {
  __shared__ typename BlockSum::TempStorage storage;
  double s = 0.0;
  for (int k = threadIdx.x; k < count; k += blockDim.x) s += partials[k];
  return BlockSum(storage).Sum(s);  // valid in thread 0
}

__global__ void plainSumKernel(const double* partials, int count, SolverScalars* s) {
  const double total = sumOfPartials(partials, count);
  if (threadIdx.x == 0) s->sum = total;
}

__global__ void initialProductKernel(const double* partials, int count, SolverScalars* s) {
  const double total = sumOfPartials(partials, count);
  if (threadIdx.x == 0) s->rz = total;
}

__global__ void alphaKernel(const double* partials, int count, SolverScalars* s) {
  if (s->done) return;
  const double pAp = sumOfPartials(partials, count);
  if (threadIdx.x == 0) s->alpha = s->rz / pAp;
}

// After the residual update: stop when |r|^2 < threshold (the iteration count is that of Eigen:
// the iteration that converges is not counted), else beta = (r.z)_new / (r.z)_old.
__global__ void convergenceKernel(const double* partials, int count, SolverScalars* s, int iteration) {
  if (s->done) return;
  const double rr = sumOfPartials(partials, count);
  __syncthreads();
  const double rz = sumOfPartials(partials + maxReductionBlocks, count);
  if (threadIdx.x != 0) return;
  s->rr = rr;
  if (rr < s->threshold) {
    s->done = 1;
    s->iterations = iteration;
    return;
  }
  s->beta = rz / s->rz;
  s->rz = rz;
}

// x += alpha p; r -= alpha A p; z = M^-1 r; partial sums of r.r and r.z.
__global__ void updateKernel(int n, const SolverScalars* s, double* x, double* r, const double* p, const double* q,
                             const double* inverseDiagonal, double* z, double* partials) {
  if (s->done) return;
  __shared__ typename BlockSum::TempStorage storage;
  const double alpha = s->alpha;
  double rr = 0.0, rz = 0.0;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    x[i] += alpha * p[i];
    const double ri = r[i] - alpha * q[i];
    const double zi = inverseDiagonal[i] * ri;
    r[i] = ri;
    z[i] = zi;
    rr += ri * ri;
    rz += ri * zi;
  }
  const double rrTotal = BlockSum(storage).Sum(rr);
  __syncthreads();
  const double rzTotal = BlockSum(storage).Sum(rz);
  if (threadIdx.x == 0) {
    partials[blockIdx.x] = rrTotal;
    partials[maxReductionBlocks + blockIdx.x] = rzTotal;
  }
}

__global__ void directionKernel(int n, const SolverScalars* s, const double* z, double* p) {
  if (s->done) return;
  const double beta = s->beta;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) p[i] = z[i] + beta * p[i];
}

// z = M^-1 r, p = z, partial sums of r.z.
__global__ void startKernel(int n, const double* r, const double* inverseDiagonal, double* z, double* p,
                            double* partials) {
  __shared__ typename BlockSum::TempStorage storage;
  double rz = 0.0;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const double zi = inverseDiagonal[i] * r[i];
    z[i] = zi;
    p[i] = zi;
    rz += r[i] * zi;
  }
  const double total = BlockSum(storage).Sum(rz);
  if (threadIdx.x == 0) partials[blockIdx.x] = total;
}

// Jacobi as Eigen's DiagonalPreconditioner (1 where the diagonal is missing or zero); identity for none.
__global__ void inverseDiagonalKernel(int rows, const int* offsets, const int* columns, const double* values,
                                      bool identity, double* inverseDiagonal) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  if (r >= rows) return;
  double inverse = 1.0;
  if (!identity)
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      if (columns[k] == r && values[k] != 0.0) inverse = 1.0 / values[k];
  inverseDiagonal[r] = inverse;
}

}  // namespace

CudaPressureSolver::CudaPressureSolver(const LinearSolverSettings& settings) : settings_(settings) {
  cusparseHandle_t handle = nullptr;
  MPS_CUSPARSE_CHECK(cusparseCreate(&handle));
  handle_ = handle;
  scalars_.resize(1);
  hostScalars_.resize(1);
  partials_.resize(2 * maxReductionBlocks);
  if (settings_.preconditioner == PreconditionerType::DIC)
    std::cerr << "Note: preconditioner DIC is not available on the GPU; the GPU solve uses diagonal (Jacobi)\n";
  if (settings_.solver == LinearSolverType::BiCGStab)
    std::cerr << "Note: the GPU backend solves the (symmetric positive definite) pressure equation with PCG, "
                 "not BiCGStab\n";
}

CudaPressureSolver::~CudaPressureSolver() {
  if (handle_) cusparseDestroy(handle_);
}

void CudaPressureSolver::resizeRows(int rows) {
  rows_ = rows;
  rowOffsets_.resize(rows + 1);
  for (auto* v : {&rhs_, &solution_, &residual_, &preconditioned_, &direction_, &product_, &inverseDiagonal_})
    v->resize(rows);
}

void CudaPressureSolver::resizeNonZeros(int nonZeros) {
  nonZeros_ = nonZeros;
  columns_.resize(nonZeros);
  values_.resize(nonZeros);
}

double CudaPressureSolver::sumOfProducts(const double* a, const double* b) {
  const int blocks = reductionBlocks(rows_);
  productPartialsKernel<<<blocks, blockSize>>>(rows_, a, b, nullptr, partials_.data());
  MPS_KERNEL_CHECK(productPartialsKernel);
  plainSumKernel<<<1, blockSize>>>(partials_.data(), blocks, scalars_.data());
  MPS_KERNEL_CHECK(plainSumKernel);
  SolverScalars s;
  copyToHost(&s, scalars_.data(), sizeof s);
  return s.sum;
}

LinearSolveReport CudaPressureSolver::solve() {
  lastSolvePath_ = smallSystemPath_;
  if (lastSolvePath_ == SmallSystemPath::automatic)
    lastSolvePath_ = rows_ <= singleBlockPcgMaxRows ? SmallSystemPath::singleBlock : SmallSystemPath::multiKernel;
  if (lastSolvePath_ == SmallSystemPath::cooperativeGrid && !singleBlock_.cooperativeGridSupported())
    lastSolvePath_ = SmallSystemPath::multiKernel;
  if (lastSolvePath_ != SmallSystemPath::multiKernel)
    return singleBlock_.solve({rows_, nonZeros_, rowOffsets_.data(), columns_.data(), values_.data(), rhs_.data(),
                               solution_.data(), residual_.data(), preconditioned_.data(), direction_.data(),
                               product_.data(), inverseDiagonal_.data()},
                              settings_,
                              lastSolvePath_ == SmallSystemPath::cooperativeGrid ? SingleBlockPcg::Launch::cooperativeGrid
                                                                                 : SingleBlockPcg::Launch::singleBlock);
  LinearSolveReport report;
  report.unknowns = rows_;
  if (rows_ == 0) return report;
  const int n = rows_;
  const int blocks = reductionBlocks(n);

  cusparseSpMatDescr_t matrix = nullptr;
  MPS_CUSPARSE_CHECK(cusparseCreateCsr(&matrix, n, n, nonZeros_, rowOffsets_.data(), columns_.data(), values_.data(),
                                       CUSPARSE_INDEX_32I, CUSPARSE_INDEX_32I, CUSPARSE_INDEX_BASE_ZERO, CUDA_R_64F));
  struct MatrixGuard {
    cusparseSpMatDescr_t m;
    ~MatrixGuard() { cusparseDestroySpMat(m); }
  } guard{matrix};
  // y = alpha A x + beta y
  auto multiply = [&](const double* x, double* y, double alpha, double beta) {
    cusparseDnVecDescr_t vx = nullptr, vy = nullptr;
    MPS_CUSPARSE_CHECK(cusparseCreateDnVec(&vx, n, const_cast<double*>(x), CUDA_R_64F));
    MPS_CUSPARSE_CHECK(cusparseCreateDnVec(&vy, n, y, CUDA_R_64F));
    std::size_t bytes = 0;
    MPS_CUSPARSE_CHECK(cusparseSpMV_bufferSize(handle_, CUSPARSE_OPERATION_NON_TRANSPOSE, &alpha, matrix, vx, &beta, vy,
                                               CUDA_R_64F, CUSPARSE_SPMV_CSR_ALG1, &bytes));
    if (bytes > spmvBuffer_.size()) spmvBuffer_.resize(bytes);
    MPS_CUSPARSE_CHECK(cusparseSpMV(handle_, CUSPARSE_OPERATION_NON_TRANSPOSE, &alpha, matrix, vx, &beta, vy,
                                    CUDA_R_64F, CUSPARSE_SPMV_CSR_ALG1, spmvBuffer_.data()));
    MPS_CUSPARSE_CHECK(cusparseDestroyDnVec(vx));
    MPS_CUSPARSE_CHECK(cusparseDestroyDnVec(vy));
  };
  auto residualNorm2 = [&] {  // |b - A x|^2 into residual_
    copyOnDevice(residual_.data(), rhs_.data(), n * sizeof(double));
    multiply(solution_.data(), residual_.data(), -1.0, 1.0);
    return sumOfProducts(residual_.data(), residual_.data());
  };

  const double bNorm = std::sqrt(sumOfProducts(rhs_.data(), rhs_.data()));
  if (bNorm == 0.0) {
    fillBytes(solution_.data(), 0, n * sizeof(double));
    return report;
  }
  report.initialResidual = std::sqrt(residualNorm2()) / bNorm;
  const double tolerance = std::max(settings_.tolerance, settings_.relTol * report.initialResidual);
  if (report.initialResidual <= tolerance) {
    report.finalResidual = report.initialResidual;
    return report;
  }

  inverseDiagonalKernel<<<blocksFor(n), blockSize>>>(n, rowOffsets_.data(), columns_.data(), values_.data(),
                                                     settings_.preconditioner == PreconditionerType::none,
                                                     inverseDiagonal_.data());
  MPS_KERNEL_CHECK(inverseDiagonalKernel);
  SolverScalars start;
  start.threshold = std::max(tolerance * tolerance * bNorm * bNorm, DBL_MIN);
  copyToDevice(scalars_.data(), &start, sizeof start);
  startKernel<<<blocks, blockSize>>>(n, residual_.data(), inverseDiagonal_.data(), preconditioned_.data(),
                                     direction_.data(), partials_.data());
  MPS_KERNEL_CHECK(startKernel);
  initialProductKernel<<<1, blockSize>>>(partials_.data(), blocks, scalars_.data());
  MPS_KERNEL_CHECK(initialProductKernel);

  SolverScalars& seen = *hostScalars_.data();
  seen.done = 0;
  for (int it = 0; it < settings_.maxIter; ++it) {
    multiply(direction_.data(), product_.data(), 1.0, 0.0);
    productPartialsKernel<<<blocks, blockSize>>>(n, direction_.data(), product_.data(), scalars_.data(),
                                                 partials_.data());
    MPS_KERNEL_CHECK(productPartialsKernel);
    alphaKernel<<<1, blockSize>>>(partials_.data(), blocks, scalars_.data());
    MPS_KERNEL_CHECK(alphaKernel);
    updateKernel<<<blocks, blockSize>>>(n, scalars_.data(), solution_.data(), residual_.data(), direction_.data(),
                                        product_.data(), inverseDiagonal_.data(), preconditioned_.data(),
                                        partials_.data());
    MPS_KERNEL_CHECK(updateKernel);
    convergenceKernel<<<1, blockSize>>>(partials_.data(), blocks, scalars_.data(), it);
    MPS_KERNEL_CHECK(convergenceKernel);
    directionKernel<<<blocks, blockSize>>>(n, scalars_.data(), preconditioned_.data(), direction_.data());
    MPS_KERNEL_CHECK(directionKernel);
    if ((it + 1) % checkInterval == 0 || it + 1 == settings_.maxIter) {
      MPS_CUDA_CHECK(cudaMemcpyAsync(&seen, scalars_.data(), sizeof seen, cudaMemcpyDeviceToHost));
      MPS_CUDA_CHECK(cudaStreamSynchronize(nullptr));
      if (seen.done) break;
    }
  }
  report.iterations = seen.done ? seen.iterations : settings_.maxIter;
  report.finalResidual = std::sqrt(residualNorm2()) / bNorm;
  report.converged = seen.done && report.finalResidual <= tolerance * (1.0 + 1e-6);
  return report;
}

std::size_t CudaPressureSolver::memoryBytes() const {
  return rowOffsets_.bytes() + columns_.bytes() + values_.bytes() + rhs_.bytes() + solution_.bytes() +
         residual_.bytes() + preconditioned_.bytes() + direction_.bytes() + product_.bytes() +
         inverseDiagonal_.bytes() + partials_.bytes() + scalars_.bytes() + spmvBuffer_.bytes() +
         singleBlock_.memoryBytes();
}

}  // namespace mps::cuda
