#pragma once
// The dimensionless variables of Martin & Moyce (1952) for a column of width a and height H0 = n^2 a
// released against a back wall (J. C. Martin, W. J. Moyce, Phil. Trans. R. Soc. A 244, 1952):
//   front:  Z = x/a,          T   = n t sqrt(g/a)
//   height: H = h/(n^2 a),    tau = t sqrt(g/a)     (no factor n, as in their Table 6)
#include <cmath>

namespace mps {

struct FrontScaling {
  double columnWidth = 1.0;   // a [m]
  double columnHeight = 1.0;  // H0 = n^2 a [m]
  double gravity = 9.81;      // |g| [m/s^2]

  double n() const { return std::sqrt(columnHeight / columnWidth); }
  double Z(double front) const { return front / columnWidth; }
  double tau(double t) const { return t * std::sqrt(gravity / columnWidth); }
  double T(double t) const { return n() * tau(t); }
  double H(double height) const { return height / columnHeight; }
};

}  // namespace mps
