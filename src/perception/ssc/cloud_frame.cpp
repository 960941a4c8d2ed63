#include "perception/ssc/cloud_frame.hpp"

#include <cmath>

#include "common/geometry.hpp"
#include "perception/ssc/voxelize.hpp"

namespace ranav::ssc {

SscFrame voxelize_cloud(const PointCloud& cloud, const GridSpec& spec, const SensorPose& pose, bool free_channel) {
  std::vector<Vec3> points = cloud_to_grid_frame(cloud, pose.height);
  const double c = std::cos(deg2rad(pose.yaw_deg)), s = std::sin(deg2rad(pose.yaw_deg));
  for (Vec3& p : points) p = Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  SscFrame f;
  f.spec = spec;
  f.input = occupancy_grid(points, spec);
  if (free_channel) f.free = free_space_grid(Vec3(0.0, 0.0, pose.height), points, {}, spec);
  f.sensor_x = pose.x;
  f.sensor_y = pose.y;
  f.sensor_z = pose.height;
  return f;
}

}  // namespace ranav::ssc
