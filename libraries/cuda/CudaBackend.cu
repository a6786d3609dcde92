#include "core/Error.hpp"
#include "cuda/CudaBackend.hpp"
#include "cuda/CudaCheck.cuh"
#include "mps/ParticleOperators.hpp"
#include "mps/PressureMatrix.hpp"

#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>

#include <algorithm>
#include <climits>

namespace mps::cuda {

// Per-particle contributions to the DensityStats, combined by a CUB reduction.
struct DensityPartial {
  double sumError;
  double maxError;
  long long interior;
  long long surface;
  long long unknowns;
};
struct CombineDensity {
  __host__ __device__ DensityPartial operator()(const DensityPartial& a, const DensityPartial& b) const {
    return {a.sumError + b.sumError, fmax(a.maxError, b.maxError), a.interior + b.interior, a.surface + b.surface,
            a.unknowns + b.unknowns};
  }
};

// Per-particle contributions to the StateCheck; "no particle" is LLONG_MAX so that min finds the first.
struct CheckPartial {
  double maxSpeed;
  double kineticEnergy;
  long long firstNonFinite;
  long long firstBreach;
  long long outflow;
};
struct CombineCheck {
  __host__ __device__ CheckPartial operator()(const CheckPartial& a, const CheckPartial& b) const {
    return {fmax(a.maxSpeed, b.maxSpeed), a.kineticEnergy + b.kineticEnergy,
            a.firstNonFinite < b.firstNonFinite ? a.firstNonFinite : b.firstNonFinite,
            a.firstBreach < b.firstBreach ? a.firstBreach : b.firstBreach, a.outflow + b.outflow};
  }
};

namespace {

__device__ int particleIndex() { return blockIdx.x * blockDim.x + threadIdx.x; }

template <int D>
__global__ void startOfStepRatesKernel(int n, const Vec<D>* x, const Vec<D>* u, const ParticleKind* kind,
                                       NeighbourList nb, MethodParameters<D> p, double* nPrev, double* dndtPrev) {
  const int i = particleIndex();
  if (i >= n || !carriesPressure(kind[i])) return;
  nPrev[i] = numberDensity<D>(i, x, nb, p.small);
  dndtPrev[i] = numberDensityRate<D>(i, x, u, nb, p.small);
}

template <int D>
__global__ void explicitTermsKernel(int n, const Vec<D>* x, const Vec<D>* u, const ParticleKind* kind,
                                    NeighbourList nb, MethodParameters<D> p, bool viscous, double dt, Vec<D>* du) {
  const int i = particleIndex();
  if (i >= n) return;
  du[i] = isFluid(kind[i]) ? dt * explicitAcceleration<D>(i, x, u, nb, p, viscous) : Vec<D>::zero();
}

// u* = u + du, r* = r + dt u* (fluid only).
template <int D>
__global__ void predictMoveKernel(int n, const ParticleKind* kind, const Vec<D>* du, double dt, Vec<D>* x,
                                  Vec<D>* u) {
  const int i = particleIndex();
  if (i >= n || !isFluid(kind[i])) return;
  u[i] += du[i];
  x[i] += dt * u[i];
}

template <int D>
__global__ void collisionKernel(int n, const Vec<D>* x, const Vec<D>* u, const ParticleKind* kind, NeighbourList nb,
                                MethodParameters<D> p, Vec<D>* du) {
  const int i = particleIndex();
  if (i >= n) return;
  du[i] = isFluid(kind[i]) ? collisionVelocityChange<D>(i, x, u, kind, nb, p) : Vec<D>::zero();
}

// u += du, r += dt du: applied after every particle has read the old velocities.
template <int D>
__global__ void applyVelocityChangeKernel(int n, const Vec<D>* du, double dt, Vec<D>* x, Vec<D>* u) {
  const int i = particleIndex();
  if (i >= n) return;
  u[i] += du[i];
  x[i] += dt * du[i];
}

template <int D>
__global__ void densitySurfaceKernel(int n, const Vec<D>* x, const ParticleKind* kind, NeighbourList nb,
                                     MethodParameters<D> p, double* density, int* unknown, DensityPartial* partial) {
  const int i = particleIndex();
  if (i >= n) return;
  DensityPartial q{0.0, 0.0, 0, 0, 0};
  int isUnknown = 0;
  if (carriesPressure(kind[i])) {
    const double ni = numberDensity<D>(i, x, nb, p.small);
    density[i] = ni;
    const int count = p.neighbourCountRule ? neighbourCount<D>(i, x, nb, p.small.re) : 0;
    const bool onSurface = isFreeSurface<D>(ni, count, p);
    isUnknown = !onSurface;
    q.surface = onSurface;
    q.unknowns = isUnknown;
    if (isFluid(kind[i]) && !onSurface) {
      const double n0 = p.smallLattice.n0;
      q.sumError = q.maxError = fabs(ni - n0) / n0;
      q.interior = 1;
    }
  }
  unknown[i] = isUnknown;
  partial[i] = q;
}

// equation holds the exclusive scan of the unknown flags: numbers increase with the particle index.
__global__ void equationNumberKernel(int n, const int* unknown, int* equation) {
  const int i = particleIndex();
  if (i < n && !unknown[i]) equation[i] = -1;
}

__global__ void rowParticleKernel(int n, const int* equation, int* rowOf) {
  const int i = particleIndex();
  if (i < n && equation[i] >= 0) rowOf[equation[i]] = i;
}

// rowLength has rows + 1 entries, the last one 0, so that its exclusive scan ends with the total.
template <int D>
__global__ void rowLengthKernel(int rows, const int* rowOf, const Vec<D>* x, const int* equation, NeighbourList nb,
                                MethodParameters<D> p, int* rowLength) {
  const int r = particleIndex();
  if (r > rows) return;
  rowLength[r] = r < rows ? pressureRowLength<D>(rowOf[r], x, equation, nb, p) : 0;
}

struct RowSources {
  const double* density;
  const double* nPrev;     // null without ECS
  const double* dndtPrev;  // null without ECS
  const double* pressure;
};

template <int D>
__global__ void fillRowKernel(int rows, const int* rowOf, const Vec<D>* x, const Vec<D>* u, const ParticleKind* kind,
                              const int* equation, NeighbourList nb, MethodParameters<D> p, double dt,
                              RowSources sources, const int* offsets, int* columns, double* values, double* rhs,
                              double* solution) {
  const int r = particleIndex();
  if (r >= rows) return;
  const int i = rowOf[r];
  const double known = fillPressureRow<D>(i, x, kind, equation, nb, p, dt, columns + offsets[r], values + offsets[r]);
  // HS and ECS read the predicted velocity u*, which is the current u at this point of the step.
  const double dndt = p.source != SourceModel::PND ? numberDensityRate<D>(i, x, u, nb, p.small) : 0.0;
  const double nPrev = sources.nPrev ? sources.nPrev[i] : 0.0;
  const double dndtPrev = sources.dndtPrev ? sources.dndtPrev[i] : 0.0;
  rhs[r] = pressureSource<D>(sources.density[i], dndt, nPrev, dndtPrev, sources.pressure[i], dt, p) + known;
  solution[r] = sources.pressure[i];  // warm start
}

__global__ void scatterPressureKernel(int n, const int* equation, const double* solution, double* pressure) {
  const int i = particleIndex();
  if (i < n) pressure[i] = equation[i] >= 0 ? solution[equation[i]] : 0.0;
}

template <int D>
__global__ void equationOfStateKernel(int n, const int* equation, const double* density, MethodParameters<D> p,
                                      double* pressure) {
  const int i = particleIndex();
  if (i < n) pressure[i] = equation[i] >= 0 ? equationOfState<D>(density[i], p) : 0.0;
}

__global__ void clampPressureKernel(int n, double* pressure) {
  const int i = particleIndex();
  if (i < n) pressure[i] = fmax(pressure[i], 0.0);
}

template <int D>
__global__ void minimumPressureKernel(int n, const Vec<D>* x, const double* pressure, const ParticleKind* kind,
                                      NeighbourList nb, MethodParameters<D> p, double* pHat) {
  const int i = particleIndex();
  if (i < n && carriesPressure(kind[i])) pHat[i] = minimumNeighbourPressure<D>(i, x, pressure, kind, nb, p);
}

template <int D>
__global__ void pressureGradientKernel(int n, const Vec<D>* x, const double* pressure, const double* pHat,
                                       const ParticleKind* kind, NeighbourList nb, MethodParameters<D> p, double scale,
                                       Vec<D>* du) {
  const int i = particleIndex();
  if (i >= n) return;
  du[i] = isFluid(kind[i]) ? -scale * pressureGradient<D>(i, x, pressure, pHat, kind, nb, p) : Vec<D>::zero();
}

template <int D>
__global__ void checkKernel(int n, const Vec<D>* x, const Vec<D>* u, const double* pressure, const ParticleKind* kind,
                            const int* inputIndex, Containment<D> containment, CheckPartial* partial) {
  const int i = particleIndex();
  if (i >= n) return;
  const long long input = inputIndex[i];  // "first" is in input order
  bool finite = isfinite(pressure[i]);
  for (int k = 0; k < D; ++k) finite = finite && isfinite(x[i][k]) && isfinite(u[i][k]);
  CheckPartial q{0.0, 0.0, finite ? LLONG_MAX : input, LLONG_MAX, 0};
  if (isFluid(kind[i])) {
    const Placement place = containment.place(x[i]);
    if (place == Placement::breached) q.firstBreach = input;
    q.outflow = place == Placement::outflow;
    const double s2 = norm2(u[i]);
    q.maxSpeed = sqrt(s2);
    q.kineticEnergy = 0.5 * s2;
  }
  partial[i] = q;
}

template <int D>
__global__ void removeOutflowKernel(int n, const Vec<D>* x, Containment<D> containment, ParticleKind* kind, Vec<D>* u,
                                    double* pressure) {
  const int i = particleIndex();
  if (i >= n || !isFluid(kind[i]) || containment.place(x[i]) != Placement::outflow) return;
  kind[i] = ParticleKind::outflow;
  u[i] = Vec<D>::zero();
  pressure[i] = 0.0;
}

template <class T>
__global__ void gatherKernel(int n, const int* from, const T* source, T* target) {
  const int s = particleIndex();
  if (s < n) target[s] = source[from[s]];
}

// buffer = buffer gathered through `from`, by way of scratch (their contents are exchanged).
template <class T>
void gather(int n, const int* from, DeviceBuffer<T>& buffer, DeviceBuffer<T>& scratch) {
  if (buffer.size() != static_cast<std::size_t>(n)) return;  // not used by this case (or no checkpoint yet)
  scratch.resize(n);
  gatherKernel<T><<<blocksFor(n), blockSize>>>(n, from, buffer.data(), scratch.data());
  MPS_KERNEL_CHECK(gatherKernel);
  buffer.swapContents(scratch);
}

std::string mebibytes(std::size_t bytes) { return std::to_string(static_cast<long long>(bytes >> 20)) + " MiB"; }

}  // namespace

template <int D>
CudaBackend<D>::CudaBackend(const MethodParameters<D>& parameters, const StepPlan& plan,
                            const LinearSolverSettings& solver, ParticleOrder order)
    : parameters_(parameters), plan_(plan), order_(order), solver_(solver) {
  if (gpuCount() == 0) throw Error("the GPU backend needs a CUDA GPU, and none is present (use -device cpu)");
}

template <int D>
std::string CudaBackend<D>::name() const {
  return "gpu (" + deviceName() + ")";
}

template <int D>
std::size_t CudaBackend<D>::estimatedBytes(std::size_t n) const {
  const std::size_t vec = sizeof(Vec<D>);
  std::size_t perParticle = 5 * vec + 3 * sizeof(double) + sizeof(ParticleKind) + 4 * sizeof(int) +
                            std::max(sizeof(DensityPartial), sizeof(CheckPartial)) + 6 * sizeof(int);
  if (plan_.startOfStepRates) perParticle += 2 * sizeof(double);
  // The input indices; storage by cell adds the kind scratch and the search's two reordering maps.
  perParticle += sizeof(int);
  if (order_ == ParticleOrder::byCell) perParticle += 2 * sizeof(int) + sizeof(ParticleKind);
  if (parameters_.gradient != GradientModel::antisymmetric) perParticle += sizeof(double);
  // Neighbour list (10 % slack) and, for the implicit pressure, the matrix row and the PCG vectors.
  const std::size_t pairs = static_cast<std::size_t>(parameters_.largeLattice.neighbourCount) + 1;
  perParticle += pairs * sizeof(int) * 11 / 10;
  if (plan_.implicitPressure) perParticle += pairs * (sizeof(int) + sizeof(double)) + 9 * sizeof(double);
  return n * perParticle + 2 * sizeof(int) * static_cast<std::size_t>(grid_.totalCells());
}

template <int D>
void CudaBackend<D>::setParticles(const ParticleSet<D>& ps, const GridGeometry<D>& grid) {
  grid_ = grid;
  const std::size_t n = ps.size();
  const std::size_t needed = estimatedBytes(n);
  const auto [freeBytes, totalBytes] = deviceMemoryInfo();
  if (needed > freeBytes)
    throw Error("not enough GPU memory: this case (" + std::to_string(n) + " particles, " +
                std::to_string(grid.totalCells()) + " grid cells) needs about " + mebibytes(needed) + ", but " +
                deviceName() + " has " + mebibytes(freeBytes) + " free of " + mebibytes(totalBytes) +
                " (use -device cpu, a tighter domain, or a larger GPU)");
  upload(x_, ps.position);
  upload(u_, ps.velocity);
  upload(p_, ps.pressure);
  upload(kind_, ps.kind);
  inputIndex_.resize(n);
  fillIdentity(inputIndex_.data(), static_cast<int>(n));
  n_.resize(n);
  fillBytes(n_.data(), 0, n * sizeof(double));
  equation_.resize(n);
  fillBytes(equation_.data(), 0xff, n * sizeof(int));
  unknown_.resize(n);
  velocityChange_.resize(n);
  if (plan_.startOfStepRates) {
    nPrev_.resize(n);
    dndtPrev_.resize(n);
    fillBytes(nPrev_.data(), 0, n * sizeof(double));
    fillBytes(dndtPrev_.data(), 0, n * sizeof(double));
  }
  if (parameters_.gradient != GradientModel::antisymmetric) {
    pHat_.resize(n);
    fillBytes(pHat_.data(), 0, n * sizeof(double));
  }
  partials_.resize(n * std::max(sizeof(DensityPartial), sizeof(CheckPartial)));
  reduced_.resize(std::max(sizeof(DensityPartial), sizeof(CheckPartial)));
}

template <int D>
void CudaBackend<D>::getParticles(ParticleSet<D>& ps) {
  const std::size_t n = size();
  ps.position.resize(n);
  ps.velocity.resize(n);
  ps.pressure.resize(n);
  ps.kind.resize(n);
  if (n == 0) return;
  // One pinned staging area for every array, copied in one go, then scattered into input order.
  const std::size_t vecBytes = n * sizeof(Vec<D>), doubleBytes = n * sizeof(double), intBytes = n * sizeof(int);
  hostStaging_.resize(2 * vecBytes + doubleBytes + intBytes + n * sizeof(ParticleKind));
  unsigned char* staging = hostStaging_.data();
  const auto* x = reinterpret_cast<const Vec<D>*>(staging);
  const auto* u = reinterpret_cast<const Vec<D>*>(staging + vecBytes);
  const auto* p = reinterpret_cast<const double*>(staging + 2 * vecBytes);
  const auto* input = reinterpret_cast<const int*>(staging + 2 * vecBytes + doubleBytes);
  const auto* kind = reinterpret_cast<const ParticleKind*>(staging + 2 * vecBytes + doubleBytes + intBytes);
  copyToHostAsync(staging, x_.data(), vecBytes);
  copyToHostAsync(staging + vecBytes, u_.data(), vecBytes);
  copyToHostAsync(staging + 2 * vecBytes, p_.data(), doubleBytes);
  copyToHostAsync(staging + 2 * vecBytes + doubleBytes, inputIndex_.data(), intBytes);
  copyToHostAsync(staging + 2 * vecBytes + doubleBytes + intBytes, kind_.data(), n * sizeof(ParticleKind));
  synchronizeDevice();
  for (std::size_t s = 0; s < n; ++s) {
    const int i = input[s];
    ps.position[i] = x[s];
    ps.velocity[i] = u[s];
    ps.pressure[i] = p[s];
    ps.kind[i] = kind[s];
  }
}

template <int D>
void CudaBackend<D>::checkpoint() {
  copyBuffer(xSaved_, x_);
  copyBuffer(uSaved_, u_);
  copyBuffer(pSaved_, p_);
}

template <int D>
void CudaBackend<D>::rollback() {
  copyBuffer(x_, xSaved_);
  copyBuffer(u_, uSaved_);
  copyBuffer(p_, pSaved_);
}

template <int D>
void CudaBackend<D>::buildNeighbours() {
  if (order_ == ParticleOrder::input) {
    search_.build(x_.data(), kind_.data(), size(), grid_, parameters_.searchRadius);
    return;
  }
  storeByCell();
  search_.buildSorted(x_.data(), kind_.data(), size(), grid_, parameters_.searchRadius);
}

// Every array whose contents are read after the next neighbour search: the state, the checkpoint
// (a rollback restores it in the new order) and the start-of-step rates (ECS). The others (number
// density, p_hat, equation numbers, velocity changes) are written before they are read in every
// step, so they serve as the scratch space.
template <int D>
void CudaBackend<D>::storeByCell() {
  const int n = size();
  search_.sortByCell(x_.data(), kind_.data(), inputIndex_.data(), n, grid_);
  const int* from = search_.gatherFrom();
  for (DeviceBuffer<Vec<D>>* v : {&x_, &u_, &xSaved_, &uSaved_}) gather(n, from, *v, velocityChange_);
  for (DeviceBuffer<double>* v : {&p_, &pSaved_, &nPrev_, &dndtPrev_}) gather(n, from, *v, n_);
  gather(n, from, kind_, kindScratch_);
  copyOnDevice(inputIndex_.data(), search_.sortedInputIndex(), n * sizeof(int));
}

template <int D>
void CudaBackend<D>::startOfStepRates() {
  const int n = size();
  startOfStepRatesKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), u_.data(), kind_.data(), search_.list(),
                                                         parameters_, nPrev_.data(), dndtPrev_.data());
  MPS_KERNEL_CHECK(startOfStepRatesKernel);
}

template <int D>
void CudaBackend<D>::predict(double dt) {
  const int n = size();
  explicitTermsKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), u_.data(), kind_.data(), search_.list(),
                                                      parameters_, plan_.viscosity, dt, velocityChange_.data());
  MPS_KERNEL_CHECK(explicitTermsKernel);
  predictMoveKernel<D><<<blocksFor(n), blockSize>>>(n, kind_.data(), velocityChange_.data(), dt, x_.data(), u_.data());
  MPS_KERNEL_CHECK(predictMoveKernel);
}

template <int D>
void CudaBackend<D>::collide(double dt) {
  const int n = size();
  collisionKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), u_.data(), kind_.data(), search_.list(), parameters_,
                                                  velocityChange_.data());
  MPS_KERNEL_CHECK(collisionKernel);
  applyVelocityChangeKernel<D><<<blocksFor(n), blockSize>>>(n, velocityChange_.data(), dt, x_.data(), u_.data());
  MPS_KERNEL_CHECK(applyVelocityChangeKernel);
}

template <int D>
DensityStats CudaBackend<D>::numberDensityAndSurface() {
  const int n = size();
  auto* partial = reinterpret_cast<DensityPartial*>(partials_.data());
  auto* total = reinterpret_cast<DensityPartial*>(reduced_.data());
  densitySurfaceKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), kind_.data(), search_.list(), parameters_,
                                                       n_.data(), unknown_.data(), partial);
  MPS_KERNEL_CHECK(densitySurfaceKernel);
  MPS_CUB(cubTemp_, "cub::DeviceReduce::Reduce (number-density statistics)", [&](void* temp, std::size_t& bytes) {
    return cub::DeviceReduce::Reduce(temp, bytes, partial, total, n, CombineDensity{},
                                     DensityPartial{0.0, 0.0, 0, 0, 0});
  });
  MPS_CUB(cubTemp_, "cub::DeviceScan::ExclusiveSum (equation numbers)", [&](void* temp, std::size_t& bytes) {
    return cub::DeviceScan::ExclusiveSum(temp, bytes, unknown_.data(), equation_.data(), n);
  });
  equationNumberKernel<<<blocksFor(n), blockSize>>>(n, unknown_.data(), equation_.data());
  MPS_KERNEL_CHECK(equationNumberKernel);
  DensityPartial sums{};
  copyToHost(&sums, total, sizeof sums);
  rows_ = static_cast<int>(sums.unknowns);
  DensityStats stats;
  stats.meanError = sums.interior > 0 ? sums.sumError / sums.interior : 0.0;
  stats.maxError = sums.maxError;
  stats.surfaceCount = sums.surface;
  stats.unknowns = sums.unknowns;
  return stats;
}

template <int D>
void CudaBackend<D>::assemblePressureEquation(double dt) {
  const int n = size();
  const int rows = rows_;
  const NeighbourList nb = search_.list();
  rowOf_.resize(std::max(rows, 1));
  rowLength_.resize(rows + 1);
  solver_.resizeRows(rows);
  rowParticleKernel<<<blocksFor(n), blockSize>>>(n, equation_.data(), rowOf_.data());
  MPS_KERNEL_CHECK(rowParticleKernel);
  // Count, scan, fill: the CSR arrays are written in place on the device.
  rowLengthKernel<D><<<blocksFor(rows + 1), blockSize>>>(rows, rowOf_.data(), x_.data(), equation_.data(), nb,
                                                         parameters_, rowLength_.data());
  MPS_KERNEL_CHECK(rowLengthKernel);
  MPS_CUB(cubTemp_, "cub::DeviceScan::ExclusiveSum (pressure row offsets)", [&](void* temp, std::size_t& bytes) {
    return cub::DeviceScan::ExclusiveSum(temp, bytes, rowLength_.data(), solver_.rowOffsets(), rows + 1);
  });
  int nonZeros = 0;
  copyToHost(&nonZeros, solver_.rowOffsets() + rows, sizeof(int));
  solver_.resizeNonZeros(nonZeros);
  if (rows == 0) return;
  const RowSources sources{n_.data(), plan_.startOfStepRates ? nPrev_.data() : nullptr,
                           plan_.startOfStepRates ? dndtPrev_.data() : nullptr, p_.data()};
  fillRowKernel<D><<<blocksFor(rows), blockSize>>>(rows, rowOf_.data(), x_.data(), u_.data(), kind_.data(),
                                                   equation_.data(), nb, parameters_, dt, sources,
                                                   solver_.rowOffsets(), solver_.columns(), solver_.values(),
                                                   solver_.rightHandSide(), solver_.solution());
  MPS_KERNEL_CHECK(fillRowKernel);
}

template <int D>
LinearSolveReport CudaBackend<D>::solvePressure() {
  const LinearSolveReport report = solver_.solve();
  const int n = size();
  scatterPressureKernel<<<blocksFor(n), blockSize>>>(n, equation_.data(), solver_.solution(), p_.data());
  MPS_KERNEL_CHECK(scatterPressureKernel);
  return report;
}

template <int D>
void CudaBackend<D>::equationOfState() {
  const int n = size();
  equationOfStateKernel<D><<<blocksFor(n), blockSize>>>(n, equation_.data(), n_.data(), parameters_, p_.data());
  MPS_KERNEL_CHECK(equationOfStateKernel);
}

template <int D>
void CudaBackend<D>::correct(double dt) {
  const int n = size();
  const NeighbourList nb = search_.list();
  if (plan_.clampNegativePressure) {
    clampPressureKernel<<<blocksFor(n), blockSize>>>(n, p_.data());
    MPS_KERNEL_CHECK(clampPressureKernel);
  }
  if (!pHat_.empty()) {
    minimumPressureKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), p_.data(), kind_.data(), nb,
                                                          parameters_, pHat_.data());
    MPS_KERNEL_CHECK(minimumPressureKernel);
  }
  // u' = -(dt/rho) grad p; u^{k+1} = u* + u'; r^{k+1} = r* + dt u' (section 5, step 6).
  pressureGradientKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), p_.data(), pHat_.data(), kind_.data(), nb,
                                                         parameters_, dt / parameters_.rho, velocityChange_.data());
  MPS_KERNEL_CHECK(pressureGradientKernel);
  applyVelocityChangeKernel<D><<<blocksFor(n), blockSize>>>(n, velocityChange_.data(), dt, x_.data(), u_.data());
  MPS_KERNEL_CHECK(applyVelocityChangeKernel);
}

template <int D>
StateCheck CudaBackend<D>::check(const Containment<D>& containment) {
  const int n = size();
  auto* partial = reinterpret_cast<CheckPartial*>(partials_.data());
  auto* total = reinterpret_cast<CheckPartial*>(reduced_.data());
  checkKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), u_.data(), p_.data(), kind_.data(), inputIndex_.data(),
                                             containment, partial);
  MPS_KERNEL_CHECK(checkKernel);
  MPS_CUB(cubTemp_, "cub::DeviceReduce::Reduce (state check)", [&](void* temp, std::size_t& bytes) {
    return cub::DeviceReduce::Reduce(temp, bytes, partial, total, n, CombineCheck{},
                                     CheckPartial{0.0, 0.0, LLONG_MAX, LLONG_MAX, 0});
  });
  CheckPartial sums{};
  copyToHost(&sums, total, sizeof sums);
  StateCheck c;
  c.maxSpeed = sums.maxSpeed;
  c.kineticEnergy = sums.kineticEnergy;
  c.firstNonFinite = sums.firstNonFinite == LLONG_MAX ? -1 : static_cast<long>(sums.firstNonFinite);
  c.firstBreach = sums.firstBreach == LLONG_MAX ? -1 : static_cast<long>(sums.firstBreach);
  c.outflow = static_cast<long>(sums.outflow);
  return c;
}

template <int D>
void CudaBackend<D>::removeOutflow(const Containment<D>& containment) {
  const int n = size();
  removeOutflowKernel<D><<<blocksFor(n), blockSize>>>(n, x_.data(), containment, kind_.data(), u_.data(), p_.data());
  MPS_KERNEL_CHECK(removeOutflowKernel);
}

template <int D>
void CudaBackend<D>::synchronize() {
  synchronizeDevice();
}

template <int D>
std::size_t CudaBackend<D>::memoryBytes() const {
  std::size_t bytes = search_.memoryBytes() + solver_.memoryBytes();
  for (const auto* v : {&x_, &u_, &velocityChange_, &xSaved_, &uSaved_}) bytes += v->bytes();
  for (const auto* v : {&p_, &pSaved_, &n_, &nPrev_, &dndtPrev_, &pHat_}) bytes += v->bytes();
  for (const auto* v : {&inputIndex_, &equation_, &unknown_, &rowOf_, &rowLength_}) bytes += v->bytes();
  return bytes + kind_.bytes() + kindScratch_.bytes() + partials_.bytes() + reduced_.bytes() + cubTemp_.bytes();
}

template <int D>
typename CudaBackend<D>::HostCsr CudaBackend<D>::neighbours() const {
  const NeighbourList nb = search_.list();
  HostCsr list;
  list.offset.resize(size() + 1);
  list.index.resize(search_.pairCount());
  copyToHost(list.offset.data(), nb.offset, list.offset.size() * sizeof(int));
  if (!list.index.empty()) copyToHost(list.index.data(), nb.index, list.index.size() * sizeof(int));
  return list;
}

template <int D>
typename CudaBackend<D>::HostCsr CudaBackend<D>::matrix() const {
  HostCsr m;
  m.offset.resize(solver_.rows() + 1);
  m.index.resize(solver_.nonZeros());
  m.value.resize(solver_.nonZeros());
  copyToHost(m.offset.data(), solver_.rowOffsets(), m.offset.size() * sizeof(int));
  if (!m.index.empty()) {
    copyToHost(m.index.data(), solver_.columns(), m.index.size() * sizeof(int));
    copyToHost(m.value.data(), solver_.values(), m.value.size() * sizeof(double));
  }
  return m;
}

template <int D>
std::vector<double> CudaBackend<D>::rightHandSide() const {
  std::vector<double> b(solver_.rows());
  if (!b.empty()) copyToHost(b.data(), solver_.rightHandSide(), b.size() * sizeof(double));
  return b;
}

template class CudaBackend<2>;
template class CudaBackend<3>;

}  // namespace mps::cuda
