// The closed loop scans with the sensing the model was trained on: the
// LMSCNet completer reads its training data's "lidar3d" and "tree" blocks.
#include "completion/lmscnet_completer.hpp"
#include "completion/ssc_model.hpp"
#undef CHECK
#include <catch2/catch.hpp>
#include <cstdio>

#include "common/error.hpp"
#include "common/params.hpp"
#include "perception/scene_completer.hpp"

using namespace ranav;
using namespace ranav::completion;

namespace {

std::string save_tiny_model(const std::string& path, const nlohmann::json& generator_params) {
  ssc::GridSpec g;
  g.nx = 16;
  g.ny = 16;
  LmscnetParams p;
  p.variant = "lmscnet-ss";
  SscModel m = SscModel::create(p, g, 2, 3);
  nlohmann::json info;
  info["data_generator"]["params"] = generator_params;
  m.set_training_info(info);
  m.save(path);
  return path;
}

}  // namespace

TEST_CASE("an LMSCNet completer reports the LiDAR and tree solids of its training data", "[completion]") {
  install_lmscnet_completer();
  nlohmann::json params;
  params["lidar3d"]["channels"] = 16;
  params["lidar3d"]["fov_up_deg"] = 15.0;
  params["tree"]["crown_base"] = 0.6;
  const std::string path = save_tiny_model("lmscnet_completer_test_16ch.pt", params);
  const CompletionSensor s = load_scene_completer(path)->sensor();
  std::remove(path.c_str());
  CHECK(s.lidar.channels == 16);
  CHECK(s.lidar.fov_up_deg == 15.0);
  CHECK(s.lidar.range_max == Lidar3DSpec().range_max);  // not recorded: the default
  CHECK(s.tree.crown_base == 0.6);
  CHECK(s.tree.trunk_radius == TreeShape().trunk_radius);
}

TEST_CASE("a model whose recorded sensing does not read is an input error naming the file and the block",
          "[completion]") {
  install_lmscnet_completer();
  nlohmann::json params;
  params["lidar3d"]["channels"] = "many";
  const std::string path = save_tiny_model("lmscnet_completer_test_bad.pt", params);
  CHECK_THROWS_AS(load_scene_completer(path), InputError);
  CHECK_THROWS_WITH(load_scene_completer(path),
                    Catch::Contains("lmscnet_completer_test_bad.pt") && Catch::Contains("lidar3d"));
  std::remove(path.c_str());
}

TEST_CASE("the committed model records the LiDAR it was trained on, and the closed loop gets it", "[completion]") {
  install_lmscnet_completer();
  const std::string path = std::string(RANAV_SOURCE_DIR) + "/results/models/lmscnet.pt";
  const SscModel m = SscModel::load(path);
  const nlohmann::json& recorded = m.training_info()["data_generator"]["params"]["lidar3d"];
  REQUIRE(recorded.is_object());
  CompletionSensor s = load_scene_completer(path)->sensor();
  CHECK(params_to_json(s.lidar) == recorded);
}
