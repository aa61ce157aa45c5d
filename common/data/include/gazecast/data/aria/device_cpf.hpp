// Where the Central Pupil Frame (CPF) of the eye gaze sits in the Aria device frame.
#pragma once

#include <Eigen/Geometry>

namespace gazecast::aria {

// T_device_cpf from the CAD extrinsics of the Aria Gen1 glasses, small frame size (projectaria_tools
// DeviceCadExtrinsics, "DVT-S"): the device frame is the left SLAM camera's, whose CAD pose in CPF is
// translation (0.069051, 0.002372, 0.009254) m with y axis (0.793353, 0, -0.608761) and z axis
// (0.607927, -0.052336, 0.792266). The large frame ("DVT-L") differs by ~2 mm. A recording's factory
// calibration (DeviceCalibration::getTransformDeviceCpf) is more exact; pass it in the annotation when known.
Eigen::Isometry3d DefaultDeviceFromCpf();

}  // namespace gazecast::aria
