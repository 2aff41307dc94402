#include "perception/hand_measurement.hpp"

namespace hri::perception {

HandMeasurement missingHandMeasurement(double t) {
  HandMeasurement m;
  m.t = t;
  return m;
}

HandShapeVertices handShapeVertices(const Eigen::Vector3d& position, double radius) {
  HandShapeVertices v;
  int i = 0;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      for (int sz = -1; sz <= 1; sz += 2) {
        v[static_cast<std::size_t>(i++)] = position + radius * Eigen::Vector3d(sx, sy, sz);
      }
    }
  }
  return v;
}

}  // namespace hri::perception
