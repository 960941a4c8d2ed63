// Obstacles read off a completed semantic grid, so that the risk model
// (Section IV) can weigh what the network saw: one perceived object per X-Y
// column and obstacle class present in that column at any height.
//
// Why columns and not clusters: the completed grid has no object boundaries,
// and one box around a non-convex cluster (an L-shaped building, a row of
// parked cars) would spread its risk over the free street between. A column
// object is a voxel-sized box, so the summed field follows the grid's shape;
// where neighbouring columns hold the same class their Gaussians overlap and
// the field inside a large obstacle exceeds a single source's peak (about
// 1.6 k for sigma = half a voxel in peak normalisation).
#pragma once
#include <cstdint>
#include <vector>

#include "common/geometry.hpp"
#include "perception/obstacle_type_classifier.hpp"
#include "perception/perceived_object.hpp"
#include "perception/ssc/ssc_grid.hpp"

namespace ranav::ssc {

/// The objects of `grid` (an SscClass per voxel, layout of `spec`; Empty,
/// Ground and kIgnore are not obstacles) with the grid's horizontal centre
/// at world point `centre`: each has the column's centre, half a voxel as
/// half extent and radius, no velocity and the type classify_obstacle_type
/// gives a first sighting at rest (a single frame shows no motion): building,
/// wall and tree Type I, person and vehicle Type III. Ordered by column
/// (x fastest, then y), then class id; ids count up from 0.
std::vector<PerceivedObject> column_objects(const std::vector<uint8_t>& grid, const GridSpec& spec,
                                            const Vec2& centre, const ObstacleTypeParams& types = {});

}  // namespace ranav::ssc
