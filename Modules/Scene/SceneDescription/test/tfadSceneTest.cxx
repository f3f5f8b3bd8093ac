#include "tfadScene.h"
#include <cmath>

#include <gtest/gtest.h>

TEST(Scene, ReadsEveryFieldAndResolvesPaths)
{
  const tfad::Scene scene = tfad::Scene::FromJson(R"({
    "volume": "abdomen-dicom",
    "transferFunction": "tf/abdomen.json",
    "camera": {"projection": "perspective", "azimuth": 30, "elevation": -10, "roll": 5, "zoom": 1.5, "viewAngle": 25},
    "image": {"width": 320, "height": 200},
    "background": [0.1, 0.2, 0.3],
    "step": 0.75,
    "effects": {"preIntegration": false, "shading": true, "earlyTermination": 0.98, "emptySpaceSkipping": false},
    "lod": {"scheme": "hq", "ratio": 30, "occlusion": "off", "cAlpha": 1.2, "cN": 0.1, "lightExponent": 0.7, "precisionLayers": false}
  })",
                                                  "/data/scenes");
  EXPECT_EQ(scene.volume, "/data/scenes/abdomen-dicom");
  EXPECT_EQ(scene.transferFunctionPath, "/data/scenes/tf/abdomen.json");
  EXPECT_EQ(scene.camera.projection, tfad::Camera::Projection::Perspective);
  EXPECT_EQ(scene.camera.azimuth, 30);
  EXPECT_EQ(scene.camera.zoom, 1.5);
  EXPECT_EQ(scene.settings.width, 320u);
  EXPECT_EQ(scene.settings.height, 200u);
  EXPECT_EQ(scene.settings.step, 0.75);
  EXPECT_FALSE(scene.settings.preIntegration);
  EXPECT_TRUE(scene.settings.shading);
  EXPECT_EQ(scene.settings.earlyTermination, 0.98);
  EXPECT_FALSE(scene.settings.emptySpaceSkipping);
  EXPECT_EQ(scene.background[2], 0.3);
  EXPECT_EQ(scene.lod.scheme, tfad::LodScheme::HighQuality);
  EXPECT_EQ(scene.lod.ratio, 30);
  EXPECT_EQ(scene.lod.occlusion, tfad::OcclusionMode::Off);
  EXPECT_EQ(scene.lod.occlusionParameters.cAlpha, 1.2);
  EXPECT_EQ(scene.lod.occlusionParameters.cN, 0.1);
  EXPECT_EQ(scene.lod.occlusionParameters.lightExponent, 0.7);
  EXPECT_FALSE(scene.lod.precisionLayers);
}

TEST(Scene, DefaultsInlineTransferFunctionAndErrors)
{
  const tfad::Scene scene = tfad::Scene::FromJson(
    R"({"transferFunction": {"color": [[0, 1, 1, 1]], "opacity": [[0, 0], [100, 0.5]]}, "camera": {"eye": [0, -500, 0], "target": [0, 0, 0], "up": [0, 0, 1], "fieldHeight": 100}})");
  ASSERT_TRUE(scene.transferFunction.has_value());
  EXPECT_FLOAT_EQ(scene.transferFunction->Evaluate(50).alpha, 0.25f);
  EXPECT_TRUE(scene.settings.preIntegration);
  EXPECT_FALSE(scene.settings.shading);
  tfad::ImageGeometry volume;
  volume.size = { 10, 10, 10 };
  const tfad::Camera camera = scene.camera.Resolve(volume);
  EXPECT_EQ(camera.fieldHeight, 100);
  EXPECT_EQ(camera.eye[1], -500);

  EXPECT_THROW(tfad::Scene::FromJson(R"({"image": {"width": 0}})"), std::runtime_error);
  EXPECT_THROW(tfad::Scene::FromJson(R"({"camera": {"projection": "fisheye"}})"), std::runtime_error);
  EXPECT_THROW(tfad::Scene::FromJson(R"({"step": -1})"), std::runtime_error);
  EXPECT_EQ(scene.lod.scheme, tfad::LodScheme::Fast);
  EXPECT_EQ(scene.lod.ratio, 15);
  try
  {
    tfad::Scene::FromJson(R"({"lod": {"occlusion": "maybe"}})");
    FAIL() << "no exception";
  }
  catch (const std::runtime_error & e)
  {
    EXPECT_STREQ(e.what(), "lod: unknown occlusion mode 'maybe' (auto, on, off)");
  }
  EXPECT_THROW(tfad::Scene::FromJson(R"({"lod": {"ratio": 0.5}})"), std::runtime_error);
  EXPECT_THROW(tfad::Scene::FromJson(R"({"lod": {"scheme": "best"}})"), std::runtime_error);
  tfad::CameraSpec partial;
  partial.eye = glm::dvec3{ 1, 2, 3 };
  EXPECT_THROW(partial.Resolve(volume), std::runtime_error);
}

TEST(Scene, ValuesThatGiveBlankImagesOrEndlessRendersAreRefusedNamingTheField)
{
  const auto error = [](const std::string & json) {
    try
    {
      tfad::Scene::FromJson(json);
    }
    catch (const std::runtime_error & e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"camera": {"zoom": 0}})"), "camera.zoom 0: must be a number from 0.001 to 1000");
  EXPECT_EQ(error(R"({"camera": {"viewAngle": 0}})"), "camera.viewAngle 0: must be a number from 1 to 170");
  EXPECT_EQ(error(R"({"camera": {"viewAngle": 180}})"), "camera.viewAngle 180: must be a number from 1 to 170");
  EXPECT_EQ(error(R"({"camera": {"azimuth": 1e300}})"), "camera.azimuth 1e+300: must be a number from -1e+06 to 1e+06");
  EXPECT_EQ(error(R"({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0], "up": [0, 0, 1]}})"),
            "camera.eye and camera.target: the same point, no view direction");
  EXPECT_EQ(error(R"({"camera": {"eye": [0, -1, 0], "target": [0, 0, 0], "up": [0, 0, 1], "fieldHeight": 0}})"),
            "camera.fieldHeight 0: must be a positive number of mm");
  EXPECT_EQ(error(R"({"effects": {"earlyTermination": 0}})"), "effects.earlyTermination 0: must be a number from 0.5 to 1");
  EXPECT_EQ(error(R"({"step": 1e-300})"), "step 1e-300: must be a number from 0.01 to 100");
  EXPECT_EQ(error(R"({"background": [0, 2, 0]})"), "background 2: must be a number from 0 to 1");
  EXPECT_EQ(error(R"({"lod": {"cN": 0}})"), "lod.cN 0: must be a number from 1e-06 to 1e+06");
  EXPECT_EQ(error(R"({"lod": {"lightExponent": -1}})"), "lod.lightExponent -1: must be a number from 1e-06 to 1e+06");
  // JSON has no NaN; the command line does, and goes through the same checks.
  tfad::Scene scene;
  scene.camera.zoom = std::nan("");
  EXPECT_THROW(scene.Validate(), std::runtime_error);
  scene.camera.zoom = 1;
  scene.settings.step = std::nan("");
  EXPECT_THROW(scene.Validate(), std::runtime_error);
  scene.settings.step = 0.5;
  EXPECT_NO_THROW(scene.Validate());
}

TEST(Scene, ATransferFunctionsShadingAndCompositingApplyWhereTheSceneIsSilent)
{
  const char * inline_ = R"({"transferFunction": {"name": "CT-Bone-MIP", "color": [[0, 1, 1, 1]], "opacity": [[0, 0], [500, 1]],
                           "shading": {"shade": true, "ambient": 0.1, "diffuse": 0.9, "specular": 0.2, "specularPower": 10}})";
  const tfad::Scene silent = tfad::Scene::FromJson(std::string(inline_) + "}");
  EXPECT_TRUE(silent.settings.shading);
  EXPECT_EQ(silent.settings.lighting, (tfad::Lighting{ 0.1, 0.9, 0.2, 10 }));
  EXPECT_EQ(silent.settings.compositing, tfad::Compositing::Maximum);

  const tfad::Scene says = tfad::Scene::FromJson(std::string(inline_) + R"(, "effects": {"shading": false, "compositing": "composite"}})");
  EXPECT_FALSE(says.settings.shading);
  EXPECT_EQ(says.settings.lighting, (tfad::Lighting{ 0.1, 0.9, 0.2, 10 })); // the coefficients still the preset's
  EXPECT_EQ(says.settings.compositing, tfad::Compositing::Emission);

  // The same for render settings alone (the experiment's), with the flags the caller has.
  tfad::RenderSettings settings;
  tfad::ApplyTransferFunctionAppearance(*silent.transferFunction, settings, false, true);
  EXPECT_TRUE(settings.shading);
  EXPECT_EQ(settings.compositing, tfad::Compositing::Emission); // given: left alone

  const tfad::Scene minimum = tfad::Scene::FromJson(R"({"effects": {"compositing": "minip"}})");
  EXPECT_EQ(minimum.settings.compositing, tfad::Compositing::Minimum);
  EXPECT_EQ(minimum.settings.lighting, tfad::Lighting{}); // no TF: TFAD's own
  try
  {
    tfad::Scene::FromJson(R"({"effects": {"compositing": "average"}})");
    FAIL() << "no exception";
  }
  catch (const std::runtime_error & e)
  {
    EXPECT_STREQ(e.what(), "effects: unknown compositing 'average' (composite, mip or minip)");
  }
}
