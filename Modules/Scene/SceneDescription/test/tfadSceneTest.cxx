#include "tfadScene.h"
#include "tfadTestFolder.h"
#include "tfadThrownError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace
{
using Code = tfad::SceneErrorCode;

void
ExpectSceneError(const std::string & json, Code code, const std::string & message)
{
  tfad::test::ExpectError<tfad::SceneError>([&] { tfad::Scene::FromJson(json); }, code, message);
}
} // namespace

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

  EXPECT_EQ(scene.lod.scheme, tfad::LodScheme::Fast);
  EXPECT_EQ(scene.lod.ratio, 15);

  ExpectSceneError(R"({"image": {"width": 0}})", Code::OutOfRange, "image 0x512: width and height must be 1 to 16384");
  ExpectSceneError(R"({"camera": {"projection": "fisheye"}})", Code::UnknownName,
                   "camera projection must be orthographic or perspective");
  ExpectSceneError(R"({"step": -1})", Code::OutOfRange, "step -1: must be a number from 0.01 to 100");
  ExpectSceneError(R"({"lod": {"occlusion": "maybe"}})", Code::UnknownName,
                   "lod: unknown occlusion mode 'maybe' (auto, on, off)");
  ExpectSceneError(R"({"lod": {"ratio": 0.5}})", Code::OutOfRange, "lod.ratio 0.5: must be a number from 1 to 1e+06");
  const auto scheme = tfad::test::ThrownError<tfad::SceneError>([] { tfad::Scene::FromJson(R"({"lod": {"scheme": "best"}})"); });
  ASSERT_TRUE(scheme);
  EXPECT_EQ(scheme->first, Code::UnknownName) << scheme->second;
  ExpectSceneError(R"({"camera": {"eye": [0, 1]}})", Code::Shape, "a vector is [x, y, z]");
  ExpectSceneError(R"({"image": {"width": 1.5}})", Code::Shape, "image.width 1.5: must be a whole number of pixels");
  ExpectSceneError(R"({"image": {"height": -3}})", Code::Shape, "image.height -3: must be a whole number of pixels");
  ExpectSceneError(R"({"image": {"height": "tall"}})", Code::Shape, "image.height \"tall\": must be a whole number of pixels");
  const auto syntax = tfad::test::ThrownError<tfad::SceneError>([] { tfad::Scene::FromJson("{\"step\": "); });
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->first, Code::Syntax);
  const auto type = tfad::test::ThrownError<tfad::SceneError>([] { tfad::Scene::FromJson(R"({"step": "fine"})"); });
  ASSERT_TRUE(type);
  EXPECT_EQ(type->first, Code::Shape);
  EXPECT_EQ(type->second.rfind("scene JSON: ", 0), 0u) << type->second;
  tfad::CameraSpec partial;
  partial.eye = glm::dvec3{ 1, 2, 3 };
  tfad::test::ExpectError<tfad::SceneError>([&] { partial.Resolve(volume); }, Code::Camera,
                                            "an explicit camera needs eye, target and up");
}

TEST(Scene, AFileThatCannotBeReadOrHoldsABadTransferFunctionIsRefusedNamingTheFile)
{
  const std::string missing = "/nonexistent/scene.json";
  tfad::test::ExpectError<tfad::SceneError>([&] { tfad::Scene::Load(missing); }, Code::Io,
                                            missing + ": cannot open the scene");
  tfad::test::ExpectError<tfad::SceneError>([&] { tfad::Scene::Load("/dev/zero"); }, Code::Io,
                                            "/dev/zero: more than 16 MiB; not a scene file");
  const std::string path = (tfad::test::FreshTestFolder() / "scene.json").string();
  std::ofstream(path) << R"({"camera": {"zoom": 0}})";
  tfad::test::ExpectError<tfad::SceneError>([&] { tfad::Scene::Load(path); }, Code::OutOfRange,
                                            path + ": camera.zoom 0: must be a number from 0.001 to 1000");
  std::ofstream(path) << R"({"transferFunction": {"color": [[0, 1, 1, 1]], "opacity": [[0, 2]]}})";
  tfad::test::ExpectError<tfad::TransferFunctionError>([&] { tfad::Scene::Load(path); },
                                                       tfad::TransferFunctionErrorCode::OutOfRange,
                                                       path + ": transfer function: opacity must lie in [0, 1] (at value 0.000000)");
}

TEST(Scene, ValuesThatGiveBlankImagesOrEndlessRendersAreRefusedNamingTheField)
{
  const auto range = [](const std::string & json, const std::string & message) {
    ExpectSceneError(json, Code::OutOfRange, message);
  };
  range(R"({"camera": {"zoom": 0}})", "camera.zoom 0: must be a number from 0.001 to 1000");
  range(R"({"camera": {"viewAngle": 0}})", "camera.viewAngle 0: must be a number from 1 to 170");
  range(R"({"camera": {"viewAngle": 180}})", "camera.viewAngle 180: must be a number from 1 to 170");
  range(R"({"camera": {"azimuth": 1e300}})", "camera.azimuth 1e+300: must be a number from -1e+06 to 1e+06");
  ExpectSceneError(R"({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0], "up": [0, 0, 1]}})", Code::Camera,
                   "camera.eye and camera.target: the same point, no view direction");
  ExpectSceneError(R"({"camera": {"up": [0, 0, 0]}})", Code::Camera, "camera.up: a zero vector");
  range(R"({"camera": {"eye": [0, -1, 0], "target": [0, 0, 0], "up": [0, 0, 1], "fieldHeight": 0}})",
        "camera.fieldHeight 0: must be a positive number of mm, at most 1e+06");
  // Finite but beyond any scanner: a ray from there would never reach its lattice's next point.
  range(R"({"camera": {"eye": [0, -1e308, 0], "target": [0, 0, 0], "up": [0, 0, 1]}})",
        "camera.eye [0, -1e+308, 0]: must lie within 1e+06 mm of 0");
  range(R"({"camera": {"eye": [0, -1, 0], "target": [0, 0, 0], "up": [0, 0, 1], "fieldHeight": 1e308}})",
        "camera.fieldHeight 1e+308: must be a positive number of mm, at most 1e+06");
  range(R"({"effects": {"earlyTermination": 0}})", "effects.earlyTermination 0: must be a number from 0.5 to 1");
  range(R"({"step": 1e-300})", "step 1e-300: must be a number from 0.01 to 100");
  range(R"({"background": [0, 2, 0]})", "background 2: must be a number from 0 to 1");
  range(R"({"lod": {"cN": 0}})", "lod.cN 0: must be a number from 1e-06 to 1e+06");
  range(R"({"lod": {"lightExponent": -1}})", "lod.lightExponent -1: must be a number from 1e-06 to 1e+06");
  // JSON has no NaN; the command line does, and goes through the same checks.
  tfad::Scene scene;
  scene.camera.zoom = std::nan("");
  tfad::test::ExpectError<tfad::SceneError>([&] { scene.Validate(); }, Code::OutOfRange,
                                            "camera.zoom nan: must be a number from 0.001 to 1000");
  scene.camera.zoom = 1;
  scene.settings.step = std::nan("");
  tfad::test::ExpectError<tfad::SceneError>([&] { scene.Validate(); }, Code::OutOfRange,
                                            "step nan: must be a number from 0.01 to 100");
  scene.camera.eye = glm::dvec3{ 0, std::nan(""), 0 };
  scene.settings.step = 0.5;
  tfad::test::ExpectError<tfad::SceneError>([&] { scene.Validate(); }, Code::OutOfRange,
                                            "camera.eye [0, nan, 0]: must be three finite numbers");
  scene.camera.eye.reset();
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
  ExpectSceneError(R"({"effects": {"compositing": "average"}})", Code::UnknownName,
                   "effects: unknown compositing 'average' (composite, mip or minip)");
}
