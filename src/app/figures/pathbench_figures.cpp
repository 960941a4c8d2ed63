// The figures of the path-search experiment (`ranav pathbench`, `ranav
// reproduce`'s pathsearch/): the risk fields of a static and a moving
// obstacle as in the paper's Fig. 3, and on the representative map the risk
// gradient, the planned paths (static environment) and the executed paths
// (dynamic environment).
#include "app/figures/pathbench_figures.hpp"

#include <cstdio>

#include "pathbench/rastar_step_planner.hpp"
#include "render/path_figures.hpp"
#include "render/png.hpp"

namespace ranav {
namespace {

std::vector<FigureBlock> figure_blocks(const PathMap& map, const std::vector<MovableObstacle>* ended) {
  std::vector<FigureBlock> out;
  for (size_t i = 0; i < map.movable.size(); ++i) {
    FigureBlock b;
    b.home = map.movable[i].home;
    if (ended && (*ended)[i].moving)
      b.final_cells = (*ended)[i].occupied(map.static_cells.width(), map.static_cells.height());
    out.push_back(b);
  }
  return out;
}

FigurePath styled(const std::string& planner, const std::vector<Cell>& cells) {
  FigurePath p;
  p.cells = cells;
  if (planner == "rastar") {
    p.label = "R-A* (paper)";
    p.bgr = cv::Scalar(30, 30, 230);
    p.style = LineStyle::Solid;
    p.thickness = 3;
  } else if (planner == "rastar-integrated") {
    p.label = "R-A* (integrated)";
    p.bgr = cv::Scalar(0, 140, 255);
    p.style = LineStyle::Dotted;
  } else if (planner == "astar") {
    p.label = "A*";
    p.bgr = cv::Scalar(220, 60, 0);
    p.style = LineStyle::Dashed;
  } else {
    p.label = "D* Lite";
    p.bgr = cv::Scalar(40, 160, 40);
    p.style = LineStyle::Dashed;
    p.thickness = 2;
  }
  return p;
}

}  // namespace

void write_pathbench_figures(const PathBenchRun& run, int rep, const std::string& dir) {
  RiskParams risk = run.config.risk;
  // A 5 x 5 static obstacle and a 2 x 2 moving one centred at (0, 0), as in the paper's Fig. 3.
  {
    RiskGridMap g = RiskGridMap::covering(Vec2(-8, -8), Vec2(8, 8), risk);
    RiskSource s;
    s.half_extent = Vec2(2.5, 2.5);
    s.cls = SemanticClass::Building;
    s.type = ObstacleType::I_Static;
    g.add_source(s);
    write_png(dir + "/risk_static_5x5.png", draw_risk_heatmap(g, Vec2(-8, -8), Vec2(8, 8), 480,
                                                              "Static 5x5 obstacle (Type I, building): risk R"));
  }
  {
    RiskGridMap g = RiskGridMap::covering(Vec2(-6, -6), Vec2(6, 6), risk);
    RiskSource s;
    s.half_extent = Vec2(1, 1);
    s.cls = SemanticClass::Person;
    s.type = ObstacleType::II_Moving;
    s.velocity = Vec2(run.config.bench.velocity_x, run.config.bench.velocity_y);
    g.add_source(s);
    char title[128];
    std::snprintf(title, sizeof title, "Moving 2x2 obstacle (Type II, person), v = (%.2f, %.2f): risk R",
                  s.velocity.x(), s.velocity.y());
    // The colour scale saturates at 30 % of the clamped peak so that the front/back asymmetry outside the
    // clamp disc shows.
    write_png(dir + "/risk_moving_2x2.png",
              draw_risk_heatmap(g, Vec2(-6, -6), Vec2(6, 6), 480, title, 0.3, s.velocity));
  }
  if (rep < 0) return;
  const MapRecord& m = run.records[rep];
  const std::string which = " (map " + std::to_string(m.index) + ")";
  const RiskGridMap g = path_map_risk_grid(m.map, m.map.movable, run.config.bench, risk);
  write_png(dir + "/risk_map_gradient.png",
            draw_risk_gradient_map(g, m.map.static_cells, figure_blocks(m.map, nullptr), 2,
                                   "Risk field and descent direction -grad R" + which));

  std::vector<FigurePath> statics;
  const auto& sn = pathbench_static_planners();
  for (size_t i = 0; i < sn.size(); ++i) statics.push_back(styled(sn[i], m.statics[i].cells));
  write_png(dir + "/paths_static.png", draw_path_comparison(m.map.static_cells, figure_blocks(m.map, nullptr),
                                                            m.map.start, m.map.goal, statics,
                                                            "Static environment: planned paths" + which));
  std::vector<FigurePath> dyn;
  const auto& dn = pathbench_dynamic_planners();
  int rastar_slot = 0;
  for (size_t i = 0; i < dn.size(); ++i) {
    dyn.push_back(styled(dn[i], m.dynamics[i].cells));
    if (dn[i] == "rastar") rastar_slot = static_cast<int>(i);
  }
  write_png(dir + "/paths_dynamic.png",
            draw_path_comparison(m.map.static_cells, figure_blocks(m.map, &m.dynamics[rastar_slot].final_movable),
                                 m.map.start, m.map.goal, dyn,
                                 "Dynamic environment: executed paths; blocks end as in the R-A* run" + which));
}

}  // namespace ranav
