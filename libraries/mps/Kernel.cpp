#include "mps/Kernel.hpp"

#include "mps/NamedChoice.hpp"

namespace mps {
namespace {

const NamedChoice<KernelType>& kernelChoice() {
  static const NamedChoice<KernelType> choice({{"gaussian", KernelType::gaussian},
                                               {"cubicSpline", KernelType::cubicSpline},
                                               {"quartic", KernelType::quartic},
                                               {"piecewiseQuadratic", KernelType::piecewiseQuadratic},
                                               {"rational", KernelType::rational},
                                               {"monaghanSpline", KernelType::monaghanSpline}});
  return choice;
}

}  // namespace

const std::vector<std::string>& kernelNames() {
  static const std::vector<std::string> names = kernelChoice().names();
  return names;
}
KernelType kernelFromName(const std::string& name) { return kernelChoice().fromName(name); }
const char* kernelName(KernelType type) { return kernelChoice().name(type).c_str(); }

}  // namespace mps
