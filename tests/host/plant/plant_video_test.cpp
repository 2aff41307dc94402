// Pictures of a physics run without a display (EGL surfaceless), and the scene file for
// mujoco-simulate: frames come at the asked rate, show the arm where it is, and the saved scene
// loads back into MuJoCo with the person's bodies in it.
#include "plant/plant_video.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "plant/mujoco_plant.hpp"

namespace hri::plant {
namespace {

namespace fs = std::filesystem;

PlantConfig modelConfig() {
  PlantConfig c;
  c.model_path = HRI_SOURCE_DIR "/host/plant/model/panda.xml";
  return c;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hri_plant_video_" + name);
  fs::remove_all(d);
  return d;
}

// 0.2 s of the arm held at q, filmed at 30 frames/s into `dir`; the first frame.
cv::Mat film(const JointVector& q, const fs::path& dir, int* frames) {
  MujocoPlant p;
  std::string error;
  EXPECT_TRUE(p.init(modelConfig(), nullptr, error)) << error;
  planning::JointState s;
  s.q = q;
  EXPECT_TRUE(p.reset(s, error)) << error;
  PlantVideo video;
  VideoConfig vc;
  vc.width = 320;
  vc.height = 240;
  EXPECT_TRUE(video.open(dir.string(), vc, error)) << error;
  p.attachVideo(&video);
  p.update(0.2);
  EXPECT_EQ(p.videoError(), "");
  video.close();
  *frames = video.frames();
  return cv::imread((dir / "frame_00000.png").string(), cv::IMREAD_GRAYSCALE);
}

TEST(PlantVideo, FramesAtTheAskedRateShowTheArmWhereItIs) {
  JointVector a, b;
  a << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8;
  b << 1.2, 0.4, 0.0, -1.2, 0.0, 1.6, 0.8;
  int na = 0, nb = 0;
  const cv::Mat fa = film(a, freshDir("a"), &na);
  const cv::Mat fb = film(b, freshDir("b"), &nb);
  EXPECT_EQ(na, 7);  // t = 0, 1/30, ..., 6/30 within 0.2 s
  EXPECT_EQ(nb, 7);
  ASSERT_EQ(fa.cols, 320);
  ASSERT_EQ(fa.rows, 240);
  ASSERT_EQ(fb.size(), fa.size());
  cv::Scalar mean, dev;
  cv::meanStdDev(fa, mean, dev);
  EXPECT_GT(dev[0], 10.0) << "a picture, not a blank buffer";
  cv::Mat diff;
  cv::absdiff(fa, fb, diff);
  EXPECT_GT(cv::countNonZero(diff > 40), 500) << "the arm in another pose is another picture";
}

TEST(PlantVideo, AFolderThatCannotBeMadeIsAnError) {
  const fs::path file = freshDir("file");
  std::ofstream(file.string()) << "x";
  PlantVideo video;
  std::string error;
  EXPECT_FALSE(video.open((file / "sub").string(), VideoConfig{}, error));
  EXPECT_NE(error.find("cannot create the video folder"), std::string::npos) << error;
  VideoConfig tiny;
  tiny.width = 4;
  EXPECT_FALSE(video.open(freshDir("tiny").string(), tiny, error));
}

TEST(PlantVideo, TheSavedSceneLoadsBackIntoMujoco) {
  MujocoPlant p;
  std::string error;
  ASSERT_TRUE(p.init(modelConfig(), nullptr, error)) << error;
  const fs::path scene = fs::temp_directory_path() / "hri_plant_scene.xml";
  ASSERT_TRUE(p.saveScene(scene.string(), error)) << error;
  char err[1000] = "";
  mjModel* m = mj_loadXML(scene.string().c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "panda_link7"), 0);
  EXPECT_EQ(m->nu, 7);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace hri::plant
