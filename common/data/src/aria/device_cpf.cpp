#include "gazecast/data/aria/device_cpf.hpp"

namespace gazecast::aria {

Eigen::Isometry3d DefaultDeviceFromCpf() {
  const Eigen::Vector3d slam_left_in_cpf(0.069051, 0.002372, 0.009254);
  const Eigen::Vector3d y_axis = Eigen::Vector3d(0.793353, 0.0, -0.608761).normalized();
  Eigen::Vector3d z_axis(0.607927, -0.052336, 0.792266);
  z_axis = (z_axis - z_axis.dot(y_axis) * y_axis).normalized();  // remove the CAD numbers' rounding
  Eigen::Isometry3d cpf_from_device = Eigen::Isometry3d::Identity();
  cpf_from_device.linear() << y_axis.cross(z_axis), y_axis, z_axis;
  cpf_from_device.translation() = slam_left_in_cpf;
  return cpf_from_device.inverse();
}

}  // namespace gazecast::aria
