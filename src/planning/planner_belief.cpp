#include "planning/planner_belief.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "planning/rebound_optimizer.hpp"

namespace ranav {

PlannerBeliefParams::PlannerBeliefParams() {
  map.mode = "ego";
  tracker.occlusion.enabled = true;
  // A small object's Gaussian (sigma = its half-extent) ends within a
  // person's step; twice the half-extent lets the R-A* path, the eq. 13
  // shift and Jr's active set reach about 1 m beyond a standing person.
  risk.sigma_factor = 2.0;
}

void PlannerBeliefParams::describe_occupancy(ParamTable& t) {
  ParamTable m;
  map.describe(m);
  // The inflation is the robot's radius plus obstacle_inflation.
  add_params_except(t, m, {"map_inflation_m"});
  t.add("obstacle_inflation", obstacle_inflation,
        "inflation beyond the robot radius [m] (EGO: 0.099, one cell)", 0, 10);
  t.add("inflate_by_robot_radius", inflate_by_robot_radius,
        "inflate obstacles by the robot radius plus obstacle_inflation (false: obstacle_inflation alone, released "
        "EGO's point robot)");
}

void PlannerBeliefParams::describe_semantic(ParamTable& t) {
  ParamTable tr;
  tracker.describe(tr);
  add_params_except(t, tr, {"map_mode", "map_window_m", "map_resolution", "map_inflation_m",
                            "map_ego_box_half_m", "map_l_hit", "map_l_miss", "map_l_min",
                            "map_l_max", "map_l_occupied"});
  ParamTable rp;
  risk.describe(rp);
  add_params_except(t, rp, {"resolution"}, "risk_");  // the raster follows the occupancy grid
  t.add("occlusion_sigma_m", occlusion_sigma_m,
        "extent of the Type III source placed at an occlusion corner [m]", 0.01, 100);
  t.add("risk_margin_m", risk_margin_m, "margin of the risk raster around start and target [m]",
        0, 100);
}

PlannerBelief::PlannerBelief(const PlannerBeliefParams& params, bool semantic, double robot_radius, RandomStream label_noise)
    : params_(params), map_([&] {
        OccupancyParams m = params.map;
        m.inflation_m = (params.inflate_by_robot_radius ? robot_radius : 0.0) + params.obstacle_inflation;
        return m;
      }()) {
  if (semantic) {
    tracker_ = std::make_unique<ScanTracker>(params_.tracker, label_noise);
    tracker_->set_seen_map(&map_);
  }
}

void PlannerBelief::update(const Scan& scan) {
  map_.update(scan);
  if (tracker_) tracker_->update(scan);
}

const std::vector<PerceivedObject>& PlannerBelief::objects() const {
  static const std::vector<PerceivedObject> kNone;
  return tracker_ ? tracker_->objects() : kNone;
}

RiskSource risk_source_of(const PerceivedObject& o) {
  RiskSource s;
  s.position = o.position;
  s.half_extent = o.half_extent.minCoeff() > 0.0 ? o.half_extent : Vec2(o.radius, o.radius);
  s.yaw = o.yaw;
  s.velocity = o.velocity;
  s.cls = o.cls;
  s.type = o.type;
  return s;
}

namespace {

// True when `raster` is a w x h raster at `origin` whose sources are
// `sources`, in order and bit for bit: its cells hold what a new one would.
bool same_raster(const RiskGridMap& raster, int w, int h, double resolution, const Vec2& origin,
                 const std::vector<RiskSource>& sources) {
  const double raster_resolution = raster.resolution();
  if (raster.width() != w || raster.height() != h || !raster.lazy() ||
      std::memcmp(&raster.origin(), &origin, sizeof origin) != 0 ||
      std::memcmp(&raster_resolution, &resolution, sizeof resolution) != 0 ||
      raster.id_count() != static_cast<int>(sources.size()))
    return false;
  for (int id = 0; id < raster.id_count(); ++id)
    if (!raster.alive(id) || !same_bits(raster.source(id), sources[id])) return false;
  return true;
}

}  // namespace

RiskSnapshot PlannerBelief::risk_snapshot(const Vec2& a, const Vec2& b, RiskSnapshot* previous) const {
  RiskSnapshot snap;
  const OccupancyGrid& g = map_.grid();
  const double m = params_.risk_margin_m;
  Cell lo = g.world_to_cell(Vec2(std::min(a.x(), b.x()) - m, std::min(a.y(), b.y()) - m));
  Cell hi = g.world_to_cell(Vec2(std::max(a.x(), b.x()) + m, std::max(a.y(), b.y()) + m));
  lo.x = std::clamp(lo.x, 0, g.width() - 1);
  lo.y = std::clamp(lo.y, 0, g.height() - 1);
  hi.x = std::clamp(hi.x, 0, g.width() - 1);
  hi.y = std::clamp(hi.y, 0, g.height() - 1);
  const int w = hi.x - lo.x + 1, h = hi.y - lo.y + 1;
  const Vec2 origin = g.origin() + Vec2(lo.x, lo.y) * g.resolution();
  snap.occupancy = OccupancyGrid(w, h, g.resolution(), origin, 0);
  for (int y = 0; y < h; ++y)
    std::copy_n(g.data().begin() + g.index(lo.x, lo.y + y), w, snap.occupancy.data().begin() + snap.occupancy.index(0, y));
  std::vector<RiskSource> sources;
  for (const PerceivedObject& o : objects()) {
    sources.push_back(risk_source_of(o));
    if (o.type == ObstacleType::II_Moving) snap.dynamic.push_back({o.position, o.velocity});
    // Jr keeps the trajectory away from every object that moves or may start
    // moving: Type II at its predicted positions, Type III where it stands.
    if (o.type != ObstacleType::I_Static)
      snap.predicted.objects.push_back({o.position, o.velocity, o.last_seen, o.radius});
  }
  if (tracker_) {
    for (const OcclusionCorner& c : tracker_->occlusion_corners()) {
      RiskSource s;
      s.position = c.position;
      s.half_extent = Vec2(params_.occlusion_sigma_m, params_.occlusion_sigma_m);
      s.cls = SemanticClass::Person;  // what may step out of the shadow
      s.type = ObstacleType::III_TemporarilyStatic;
      s.weight = c.weight;
      sources.push_back(s);
    }
  }
  if (previous) {
    if (same_raster(previous->risk, w, h, g.resolution(), origin, sources)) {
      snap.risk = std::move(previous->risk);
      // A moved-from map keeps its size but not its cells: emptied, a caller
      // that passes `previous` again gets a new raster, not that husk.
      previous->risk = RiskGridMap();
      return snap;
    }
    // Freed before the new raster takes as much memory: kept alive, it gave
    // every new raster fresh pages (about 50 us a plan on the paper scenes).
    previous->risk = RiskGridMap();
  }
  RiskParams rp = params_.risk;
  rp.resolution = g.resolution();
  snap.risk = RiskGridMap(w, h, g.resolution(), origin, rp);
  // The search and the initialisation read a fraction of the window.
  snap.risk.set_lazy();
  // All sources rasterised at once: the same sums in the same order as adding
  // them one by one, without recomputing the cells where their windows overlap.
  snap.risk.add_sources(sources);
  return snap;
}

}  // namespace ranav
