#include "tfadScene.h"

#include "tfadSidecarLocation.h"
#include "tfadTextFile.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
glm::dvec3
ToVector(const nlohmann::json & j)
{
  if (!j.is_array() || j.size() != 3)
  {
    throw SceneError(SceneErrorCode::Shape, "a vector is [x, y, z]");
  }
  return { j[0].get<double>(), j[1].get<double>(), j[2].get<double>() };
}

std::string
Resolve(const std::string & folder, const std::string & path)
{
  const std::filesystem::path p(path);
  return p.is_absolute() || path.empty() || IsUrl(path) ? path : (std::filesystem::path(folder) / p).string();
}
} // namespace

Camera
CameraSpec::Resolve(const ImageGeometry & volume) const
{
  if (eye || target || up)
  {
    if (!(eye && target && up))
    {
      throw SceneError(SceneErrorCode::Camera, "an explicit camera needs eye, target and up");
    }
    Camera camera;
    camera.projection = projection;
    camera.eye = *eye;
    camera.target = *target;
    camera.up = *up;
    camera.viewAngle = viewAngle;
    camera.fieldHeight = fieldHeight.value_or(2 * VolumeRadius(volume) / zoom);
    if (glm::length(glm::cross(camera.target - camera.eye, camera.up)) < 1e-9)
    {
      throw SceneError(SceneErrorCode::Camera, "the camera's up vector is parallel to its view direction");
    }
    return camera;
  }
  return Camera::Orbit(volume, azimuth, elevation, roll, zoom, projection, viewAngle);
}

Scene
Scene::Load(const std::string & path)
{
  const TextFile file = ReadTextFile(path, kMostTextFileBytes);
  if (file.status == TextFile::Status::CannotOpen)
  {
    throw SceneError(SceneErrorCode::Io, path + ": cannot open the scene");
  }
  if (file.status == TextFile::Status::TooLarge)
  {
    throw SceneError(SceneErrorCode::Io, path + ": more than " + std::to_string(kMostTextFileBytes >> 20) + " MiB; not a scene file");
  }
  try
  {
    return FromJson(file.text, std::filesystem::path(path).parent_path().string());
  }
  catch (const SceneError & e)
  {
    throw e.In(path);
  }
  catch (const TransferFunctionError & e)
  {
    throw e.In(path);
  }
}

namespace
{
void
ReadCamera(const nlohmann::json & c, CameraSpec & camera)
{
  const std::string projection = c.value("projection", std::string("orthographic"));
  if (projection != "orthographic" && projection != "perspective")
  {
    throw SceneError(SceneErrorCode::UnknownName, "camera projection must be orthographic or perspective");
  }
  camera.projection = projection == "perspective" ? Camera::Projection::Perspective : Camera::Projection::Orthographic;
  camera.azimuth = c.value("azimuth", 0.0);
  camera.elevation = c.value("elevation", 0.0);
  camera.roll = c.value("roll", 0.0);
  camera.zoom = c.value("zoom", 1.0);
  camera.viewAngle = c.value("viewAngle", 30.0);
  if (c.contains("eye"))
    camera.eye = ToVector(c["eye"]);
  if (c.contains("target"))
    camera.target = ToVector(c["target"]);
  if (c.contains("up"))
    camera.up = ToVector(c["up"]);
  if (c.contains("fieldHeight"))
    camera.fieldHeight = c["fieldHeight"].get<double>();
}

/** The image's width and height: whole numbers of pixels (JSON's 1.5 would truncate to 1). */
void
ReadImageSize(const nlohmann::json & image, RenderSettings & settings)
{
  for (const auto & [name, side] : { std::pair{ "width", &settings.width }, std::pair{ "height", &settings.height } })
  {
    if (!image.contains(name))
    {
      continue;
    }
    const nlohmann::json & value = image[name];
    if (!value.is_number_integer() || value.get<long long>() < 0)
    {
      throw SceneError(SceneErrorCode::Shape, std::string("image.") + name + " " + value.dump() + ": must be a whole number of pixels");
    }
    *side = value.get<std::size_t>();
  }
}

void
ReadEffects(const nlohmann::json & e, Scene & scene)
{
  scene.settings.preIntegration = e.value("preIntegration", scene.settings.preIntegration);
  scene.shadingGiven = e.contains("shading");
  scene.settings.shading = e.value("shading", scene.settings.shading);
  if (e.contains("compositing"))
  {
    try
    {
      scene.settings.compositing = ParseCompositing(e["compositing"].get<std::string>());
    }
    catch (const TransferFunctionError & error)
    {
      throw SceneError(SceneErrorCode::UnknownName, std::string("effects: ") + error.what());
    }
    scene.compositingGiven = true;
  }
  scene.settings.earlyTermination = e.value("earlyTermination", scene.settings.earlyTermination);
  scene.settings.emptySpaceSkipping = e.value("emptySpaceSkipping", scene.settings.emptySpaceSkipping);
  scene.settings.adaptiveSampling = e.value("adaptiveSampling", scene.settings.adaptiveSampling);
}

void
ReadLod(const nlohmann::json & l, LodSettings & lod)
{
  try
  {
    if (l.contains("scheme"))
      lod.scheme = ParseLodScheme(l["scheme"].get<std::string>());
    if (l.contains("occlusion"))
      lod.occlusion = ParseOcclusionMode(l["occlusion"].get<std::string>());
  }
  catch (const std::invalid_argument & e)
  {
    throw SceneError(SceneErrorCode::UnknownName, std::string("lod: ") + e.what());
  }
  lod.ratio = l.value("ratio", lod.ratio);
  lod.occlusionParameters.cAlpha = l.value("cAlpha", lod.occlusionParameters.cAlpha);
  lod.occlusionParameters.cN = l.value("cN", lod.occlusionParameters.cN);
  lod.occlusionParameters.lightExponent = l.value("lightExponent", lod.occlusionParameters.lightExponent);
  lod.precisionLayers = l.value("precisionLayers", lod.precisionLayers);
}
} // namespace

Scene
Scene::FromJson(const std::string & text, const std::string & folder)
{
  Scene scene;
  try
  {
    const nlohmann::json j = nlohmann::json::parse(text);
    scene.volume = Resolve(folder, j.value("volume", std::string()));
    if (j.contains("transferFunction"))
    {
      const auto & tf = j["transferFunction"];
      if (tf.is_string())
      {
        scene.transferFunctionPath = Resolve(folder, tf.get<std::string>());
      }
      else
      {
        scene.transferFunction = TransferFunction::FromJson(tf.dump());
      }
    }
    if (j.contains("camera"))
    {
      ReadCamera(j["camera"], scene.camera);
    }
    if (j.contains("image"))
    {
      ReadImageSize(j["image"], scene.settings);
    }
    if (j.contains("background"))
    {
      const glm::dvec3 b = ToVector(j["background"]);
      scene.background = { b[0], b[1], b[2] };
    }
    scene.settings.step = j.value("step", scene.settings.step);
    if (j.contains("effects"))
    {
      ReadEffects(j["effects"], scene);
    }
    if (j.contains("lod"))
    {
      ReadLod(j["lod"], scene.lod);
    }
  }
  catch (const nlohmann::json::parse_error & e)
  {
    throw SceneError(SceneErrorCode::Syntax, std::string("scene JSON: ") + e.what());
  }
  catch (const nlohmann::json::exception & e)
  {
    throw SceneError(SceneErrorCode::Shape, std::string("scene JSON: ") + e.what());
  }
  scene.ApplyTransferFunctionAppearance();
  scene.Validate();
  return scene;
}

void
ApplyTransferFunctionAppearance(const TransferFunction & tf, RenderSettings & settings, bool shadingGiven,
                                bool compositingGiven)
{
  if (const std::optional<PresetShading> & preset = tf.Shading())
  {
    settings.lighting = preset->lighting;
    settings.shading = shadingGiven ? settings.shading : preset->shade;
  }
  if (!compositingGiven)
  {
    settings.compositing = tf.IntendedCompositing();
  }
}

void
Scene::ApplyTransferFunctionAppearance()
{
  if (transferFunction)
  {
    tfad::ApplyTransferFunctionAppearance(*transferFunction, settings, shadingGiven, compositingGiven);
  }
}

} // namespace tfad
