// One SSC frame from the simulator: a 3-D scan voxelised in the grid centred
// on the sensor, with (optionally) the ground truth of the world around it.
#pragma once
#include "perception/ssc/point_cloud_io.hpp"
#include "perception/ssc/semantic_ground_truth.hpp"
#include "perception/ssc/ssc_grid.hpp"
#include "sensing/lidar3d.hpp"

namespace ranav::ssc {

/// The SSC class of a return (Ground, an obstacle's class, or Empty for no
/// return and for obstacles of class unknown, whose voxels the ground truth
/// ignores).
uint8_t return_class(const LidarReturn& r);

/// The scan's returns as a recorded cloud would hold them: relative to the
/// sensor (x, y along the world axes, z up), float32, with the return's class
/// as label; rays without a return are left out.
PointCloud scan_cloud(const Scan3D& scan);

/// The input side of a frame: occupancy, free space (when `free_channel`) and
/// hit classes of `scan` in the grid centred on the scan's origin. The label
/// is left empty.
SscFrame voxelize_scan(const Scan3D& scan, const GridSpec& spec, bool free_channel);

/// A whole frame: voxelize_scan plus semantic_ground_truth of `world` at the
/// time of the scan.
SscFrame make_frame(const World& world, const Scan3D& scan, const GridSpec& spec, bool free_channel,
                    const TreeShape& tree, const GroundTruthParams& gt);

}  // namespace ranav::ssc
