#include "cpu/CpuBackend.hpp"

#include "mps/ParticleOperators.hpp"
#include "mps/PressureMatrix.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace mps::cpu {

template <int D>
CpuBackend<D>::CpuBackend(const MethodParameters<D>& parameters, const StepPlan& plan,
                          const LinearSolverSettings& solver)
    : parameters_(parameters), plan_(plan), solver_(solver) {}

template <int D>
std::string CpuBackend<D>::name() const {
  return "cpu (" + std::to_string(omp_get_max_threads()) + " threads)";
}

template <int D>
void CpuBackend<D>::setParticles(const ParticleSet<D>& ps, const GridGeometry<D>& grid) {
  grid_ = grid;
  x_ = ps.position;
  u_ = ps.velocity;
  p_ = ps.pressure;
  kind_ = ps.kind;
  const std::size_t n = ps.size();
  n_.assign(n, 0.0);
  equation_.assign(n, -1);
  if (parameters_.neighbourCountRule) neighbourCount_.assign(n, 0);
  if (plan_.startOfStepRates) {
    nPrev_.assign(n, 0.0);
    dndtPrev_.assign(n, 0.0);
  }
  if (parameters_.gradient != GradientModel::antisymmetric) pHat_.assign(n, 0.0);
}

template <int D>
void CpuBackend<D>::getParticles(ParticleSet<D>& ps) {
  ps.position = x_;
  ps.velocity = u_;
  ps.pressure = p_;
  ps.kind = kind_;
}

template <int D>
void CpuBackend<D>::checkpoint() {
  xSaved_ = x_;
  uSaved_ = u_;
  pSaved_ = p_;
}

template <int D>
void CpuBackend<D>::rollback() {
  x_ = xSaved_;
  u_ = uSaved_;
  p_ = pSaved_;
}

template <int D>
void CpuBackend<D>::buildNeighbours() {
  search_.build(x_, kind_, grid_, parameters_.searchRadius);
}

template <int D>
void CpuBackend<D>::startOfStepRates() {
  const NeighbourList nb = search_.list();
  const int n = size();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!carriesPressure(kind_[i])) continue;
    nPrev_[i] = numberDensity<D>(i, x_.data(), nb, parameters_.small);
    dndtPrev_[i] = numberDensityRate<D>(i, x_.data(), u_.data(), nb, parameters_.small);
  }
}

template <int D>
void CpuBackend<D>::predict(double dt) {
  const NeighbourList nb = search_.list();
  const int n = size();
  const bool viscous = plan_.viscosity;
  // The viscous sum reads the neighbours' u: u* goes to a separate array.
  velocityChange_.assign(n, Vec<D>::zero());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (isFluid(kind_[i]))
      velocityChange_[i] = dt * explicitAcceleration<D>(i, x_.data(), u_.data(), nb, parameters_, viscous);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!isFluid(kind_[i])) continue;
    u_[i] += velocityChange_[i];
    x_[i] += dt * u_[i];
  }
}

template <int D>
void CpuBackend<D>::collide(double dt) {
  const NeighbourList nb = search_.list();
  const int n = size();
  velocityChange_.assign(n, Vec<D>::zero());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (isFluid(kind_[i]))
      velocityChange_[i] = collisionVelocityChange<D>(i, x_.data(), u_.data(), kind_.data(), nb, parameters_);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    u_[i] += velocityChange_[i];
    x_[i] += dt * velocityChange_[i];
  }
}

template <int D>
DensityStats CpuBackend<D>::numberDensityAndSurface() {
  const NeighbourList nb = search_.list();
  const int n = size();
  const double n0 = parameters_.smallLattice.n0;
  std::vector<char> unknown(n, 0);
  double sumError = 0.0, maxError = 0.0;
  long interior = 0, surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : sumError, interior, surface) reduction(max : maxError)
  for (int i = 0; i < n; ++i) {
    if (!carriesPressure(kind_[i])) continue;
    n_[i] = numberDensity<D>(i, x_.data(), nb, parameters_.small);
    const int count = parameters_.neighbourCountRule ? neighbourCount<D>(i, x_.data(), nb, parameters_.small.re) : 0;
    const bool onSurface = isFreeSurface<D>(n_[i], count, parameters_);
    unknown[i] = !onSurface;
    surface += onSurface;
    if (isFluid(kind_[i]) && !onSurface) {
      const double e = std::fabs(n_[i] - n0) / n0;
      sumError += e;
      maxError = std::max(maxError, e);
      ++interior;
    }
  }
  long next = 0;
  for (int i = 0; i < n; ++i) equation_[i] = unknown[i] ? static_cast<int>(next++) : -1;
  DensityStats stats;
  stats.meanError = interior > 0 ? sumError / interior : 0.0;
  stats.maxError = maxError;
  stats.surfaceCount = surface;
  stats.unknowns = next;
  return stats;
}

template <int D>
void CpuBackend<D>::assemblePressureEquation(double dt) {
  const NeighbourList nb = search_.list();
  const int n = size();
  const int rows = static_cast<int>(std::count_if(equation_.begin(), equation_.end(), [](int e) { return e >= 0; }));
  std::vector<int> rowOf(rows);
  for (int i = 0; i < n; ++i)
    if (equation_[i] >= 0) rowOf[equation_[i]] = i;

  // Count, scan, fill: the CSR arrays are written in place into the Eigen matrix.
  std::vector<int> outer(rows + 1, 0);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r) outer[r + 1] = pressureRowLength<D>(rowOf[r], x_.data(), equation_.data(), nb, parameters_);
  for (int r = 0; r < rows; ++r) outer[r + 1] += outer[r];
  matrix_.resize(rows, rows);
  matrix_.resizeNonZeros(outer[rows]);
  std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
  int* cols = matrix_.innerIndexPtr();
  double* values = matrix_.valuePtr();
  rhs_.resize(rows);
  solution_.resize(rows);
  // HS and ECS read the predicted velocity u*, which is the current u at this point of the step.
  const bool rates = parameters_.source != SourceModel::PND;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r) {
    const int i = rowOf[r];
    const double known = fillPressureRow<D>(i, x_.data(), kind_.data(), equation_.data(), nb, parameters_, dt,
                                            cols + outer[r], values + outer[r]);
    const double dndt = rates ? numberDensityRate<D>(i, x_.data(), u_.data(), nb, parameters_.small) : 0.0;
    const double nPrev = plan_.startOfStepRates ? nPrev_[i] : 0.0;
    const double dndtPrev = plan_.startOfStepRates ? dndtPrev_[i] : 0.0;
    rhs_[r] = pressureSource<D>(n_[i], dndt, nPrev, dndtPrev, p_[i], dt, parameters_) + known;
    solution_[r] = p_[i];  // warm start
  }
}

template <int D>
LinearSolveReport CpuBackend<D>::solvePressure() {
  LinearSolveReport report = solveLinearSystem(matrix_, rhs_, solution_, solver_);
  const int n = size();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) p_[i] = equation_[i] >= 0 ? solution_[equation_[i]] : 0.0;
  return report;
}

template <int D>
void CpuBackend<D>::equationOfState() {
  const int n = size();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) p_[i] = equation_[i] >= 0 ? mps::equationOfState<D>(n_[i], parameters_) : 0.0;
}

template <int D>
void CpuBackend<D>::correct(double dt) {
  const NeighbourList nb = search_.list();
  const int n = size();
  if (plan_.clampNegativePressure) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) p_[i] = std::max(p_[i], 0.0);
  }
  if (!pHat_.empty()) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
      if (carriesPressure(kind_[i]))
        pHat_[i] = minimumNeighbourPressure<D>(i, x_.data(), p_.data(), kind_.data(), nb, parameters_);
  }
  // u' = -(dt/rho) grad p; u^{k+1} = u* + u'; r^{k+1} = r* + dt u' (section 5, step 6). The gradient
  // reads the neighbours' positions, so positions move only after every u' is known.
  const double scale = dt / parameters_.rho;
  velocityChange_.assign(n, Vec<D>::zero());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (isFluid(kind_[i]))
      velocityChange_[i] =
          -scale * pressureGradient<D>(i, x_.data(), p_.data(), pHat_.data(), kind_.data(), nb, parameters_);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    u_[i] += velocityChange_[i];
    x_[i] += dt * velocityChange_[i];
  }
}

template <int D>
StateCheck CpuBackend<D>::check(const Containment<D>& containment) {
  StateCheck c;
  const int n = size();
  for (int i = 0; i < n; ++i) {
    bool finite = std::isfinite(p_[i]);
    for (int k = 0; k < D; ++k) finite = finite && std::isfinite(x_[i][k]) && std::isfinite(u_[i][k]);
    if (!finite && c.firstNonFinite < 0) c.firstNonFinite = i;
    if (!isFluid(kind_[i])) continue;
    const Placement place = containment.place(x_[i]);
    if (place == Placement::breached && c.firstBreach < 0) c.firstBreach = i;
    c.outflow += place == Placement::outflow;
    const double s2 = norm2(u_[i]);
    c.maxSpeed = std::max(c.maxSpeed, std::sqrt(s2));
    c.kineticEnergy += 0.5 * s2;
  }
  return c;
}

template <int D>
void CpuBackend<D>::removeOutflow(const Containment<D>& containment) {
  const int n = size();
  for (int i = 0; i < n; ++i)
    if (isFluid(kind_[i]) && containment.place(x_[i]) == Placement::outflow) {
      kind_[i] = ParticleKind::outflow;
      u_[i] = Vec<D>::zero();
      p_[i] = 0.0;
    }
}

template <int D>
std::size_t CpuBackend<D>::memoryBytes() const {
  const std::size_t vecs = x_.capacity() + u_.capacity() + velocityChange_.capacity() + xSaved_.capacity() + uSaved_.capacity();
  const std::size_t scalars = p_.capacity() + n_.capacity() + nPrev_.capacity() + dndtPrev_.capacity() +
                              pHat_.capacity() + pSaved_.capacity() + 3 * static_cast<std::size_t>(rhs_.size());
  const std::size_t matrix = static_cast<std::size_t>(matrix_.nonZeros()) * (sizeof(double) + sizeof(int)) +
                             sizeof(int) * (static_cast<std::size_t>(matrix_.rows()) + 1);
  return vecs * sizeof(Vec<D>) + scalars * sizeof(double) + matrix + search_.memoryBytes() +
         sizeof(int) * (equation_.capacity() + neighbourCount_.capacity()) + kind_.capacity();
}

template class CpuBackend<2>;
template class CpuBackend<3>;

}  // namespace mps::cpu
