#pragma once
// The CPU backend: the stages of Backend.hpp as OpenMP loops over the shared per-particle formulas,
// the pressure matrix assembled directly in CSR and solved with Eigen.
#include "cpu/CpuNeighbourSearch.hpp"
#include "cpu/CpuPressureSolver.hpp"
#include "mps/Backend.hpp"

#include <Eigen/SparseCore>

#include <vector>

namespace mps::cpu {

template <int D>
class CpuBackend final : public Backend<D> {
 public:
  CpuBackend(const MethodParameters<D>& parameters, const StepPlan& plan, const LinearSolverSettings& solver);

  std::string name() const override;
  void setParticles(const ParticleSet<D>& particles, const GridGeometry<D>& grid) override;
  void getParticles(ParticleSet<D>& particles) override;
  void checkpoint() override;
  void rollback() override;
  void buildNeighbours() override;
  void startOfStepRates() override;
  void predict(double dt) override;
  void collide(double dt) override;
  DensityStats numberDensityAndSurface() override;
  void assemblePressureEquation(double dt) override;
  LinearSolveReport solvePressure() override;
  void equationOfState() override;
  void correct(double dt) override;
  StateCheck check(const Containment<D>& containment) override;
  void removeOutflow(const Containment<D>& containment) override;
  std::size_t memoryBytes() const override;

  // For tests: the state of the last stages.
  const std::vector<double>& numberDensities() const { return n_; }
  const std::vector<int>& equations() const { return equation_; }
  const SparseMatrix& matrix() const { return matrix_; }
  const Eigen::VectorXd& rightHandSide() const { return rhs_; }
  NeighbourList neighbours() const { return search_.list(); }

 private:
  int size() const { return static_cast<int>(x_.size()); }

  MethodParameters<D> parameters_;
  StepPlan plan_;
  LinearSolverSettings solver_;
  GridGeometry<D> grid_;
  CpuNeighbourSearch<D> search_;

  std::vector<Vec<D>> x_, u_;
  std::vector<double> p_;
  std::vector<ParticleKind> kind_;
  std::vector<double> n_;                   // n* (number density at the predicted positions)
  std::vector<int> neighbourCount_;         // N* (free-surface neighbour-count rule only)
  std::vector<int> equation_;               // pressure unknown number, -1 if none
  std::vector<double> nPrev_, dndtPrev_;    // ECS only
  std::vector<double> pHat_;                // standard and CMPS gradients only
  std::vector<Vec<D>> velocityChange_;     // a stage's du, applied after every particle has read u
  std::vector<Vec<D>> xSaved_, uSaved_;
  std::vector<double> pSaved_;
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_, solution_;
};

}  // namespace mps::cpu
