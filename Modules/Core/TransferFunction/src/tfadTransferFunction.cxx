#include "tfadTransferFunction.h"

#include "tfadTextFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <tuple>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
constexpr double kMaxOpacity = 0.99999; // a finite extinction: full opacity would be tau = infinity
// Bounds of a TF's points: values any modality writes (beyond them their differences overflow),
// and a count far above any preset's (Slicer's have a few dozen).
constexpr double      kMostValue = 1e7;
constexpr std::size_t kMostPoints = 100000;

template <typename TPoint, typename TGet>
double
Interpolate(const std::vector<TPoint> & points, double value, TGet && get)
{
  if (value <= points.front().value)
  {
    return get(points.front());
  }
  if (value >= points.back().value)
  {
    return get(points.back());
  }
  const auto after = std::upper_bound(points.begin(), points.end(), value,
                                      [](double v, const TPoint & p) { return v < p.value; });
  const TPoint & a = *(after - 1);
  const TPoint & b = *after;
  const double   t = b.value > a.value ? (value - a.value) / (b.value - a.value) : 1.0;
  return get(a) + t * (get(b) - get(a));
}

std::string
ReadText(const std::string & path)
{
  TextFile file = ReadTextFile(path, kMostTextFileBytes);
  if (file.status == TextFile::Status::CannotOpen)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Io, path + ": cannot open the transfer function");
  }
  if (file.status == TextFile::Status::TooLarge)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Io, path + ": more than " + std::to_string(kMostTextFileBytes >> 20) +
                                                                 " MiB; not a transfer function or preset file");
  }
  return std::move(file.text);
}

/** The numbers of a Slicer list attribute "N v1 v2 ... vN". */
std::vector<double>
SlicerList(const std::string & element, const std::string & attribute, const std::string & preset)
{
  const std::string key = attribute + "=\"";
  const auto        start = element.find(key);
  if (start == std::string::npos)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Shape, "Slicer preset " + preset + " has no " + attribute);
  }
  const auto          end = element.find('"', start + key.size());
  std::istringstream  in(element.substr(start + key.size(), end - start - key.size()));
  long long           count = -1;
  std::vector<double> values;
  if (!(in >> count) || count < 0)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Shape, "Slicer preset " + preset + ": " + attribute + " does not start with a count of numbers");
  }
  for (double v; in >> v;)
  {
    values.push_back(v);
  }
  if (!in.eof() || values.size() != std::size_t(count))
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Shape, "Slicer preset " + preset + ": " + attribute + " announces " + std::to_string(count) +
                             " numbers but has " + std::to_string(values.size()) + (in.eof() ? "" : " and text that is not a number"));
  }
  return values;
}

/** A single-number attribute of a preset (shade, ambient, ...), or none when absent. */
std::optional<double>
SlicerNumber(const std::string & element, const std::string & attribute, const std::string & preset)
{
  const std::string key = " " + attribute + "=\"";
  const auto        start = element.find(key);
  if (start == std::string::npos)
  {
    return std::nullopt;
  }
  const auto         end = element.find('"', start + key.size());
  std::istringstream in(element.substr(start + key.size(), end - start - key.size()));
  double             value = 0;
  if (!(in >> value) || !(in >> std::ws).eof() || !std::isfinite(value))
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Shape, "Slicer preset " + preset + ": " + attribute + " is not a number");
  }
  return value;
}

/** Checks shading coefficients: reflectances in [0, 1], a specular power in [0, 128] (VTK's range). */
void
CheckLighting(const Lighting & l, const std::string & where)
{
  for (const auto & [name, value, most] : { std::tuple{ "ambient", l.ambient, 1.0 }, std::tuple{ "diffuse", l.diffuse, 1.0 },
                                            std::tuple{ "specular", l.specular, 1.0 },
                                            std::tuple{ "specularPower", l.specularPower, 128.0 } })
  {
    if (!(value >= 0 && value <= most))
    {
      throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, where + ": " + name + " must lie in [0, " + (most == 1.0 ? "1" : "128") + "], not " +
                               std::to_string(value));
    }
  }
}
} // namespace

TransferFunction::TransferFunction(std::string name, std::vector<ColorPoint> color, std::vector<OpacityPoint> opacity)
  : m_Name(std::move(name))
  , m_Color(std::move(color))
  , m_Opacity(std::move(opacity))
{
  if (m_Color.empty() || m_Opacity.empty())
  {
    throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, "a transfer function needs at least one colour and one opacity point");
  }
  if (m_Color.size() + m_Opacity.size() > kMostPoints)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, std::to_string(m_Color.size() + m_Opacity.size()) +
                                                                         " points; a transfer function has at most " +
                                                                         std::to_string(kMostPoints));
  }
  const auto checkValue = [](double value) {
    if (!(std::abs(value) <= kMostValue))
    {
      std::ostringstream text;
      text << "a point at value " << value << "; points lie within " << kMostValue << " of 0 (CT's values lie within 4000)";
      throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, text.str());
    }
  };
  for (const ColorPoint & c : m_Color)
  {
    checkValue(c.value);
  }
  for (const OpacityPoint & o : m_Opacity)
  {
    checkValue(o.value);
  }
  for (const ColorPoint & c : m_Color)
  {
    for (double channel : { c.r, c.g, c.b })
    {
      if (!(channel >= 0 && channel <= 1))
      {
        throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, "colour components must lie in [0, 1] (at value " + std::to_string(c.value) + ")");
      }
    }
  }
  for (const OpacityPoint & o : m_Opacity)
  {
    if (!(o.alpha >= 0 && o.alpha <= 1))
    {
      throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, "opacity must lie in [0, 1] (at value " + std::to_string(o.value) + ")");
    }
  }
  std::stable_sort(m_Color.begin(), m_Color.end(), [](auto & a, auto & b) { return a.value < b.value; });
  std::stable_sort(m_Opacity.begin(), m_Opacity.end(), [](auto & a, auto & b) { return a.value < b.value; });
}

ColorOpacity
TransferFunction::Evaluate(double value) const
{
  ColorOpacity result;
  result.r = float(Interpolate(m_Color, value, [](const ColorPoint & p) { return p.r; }));
  result.g = float(Interpolate(m_Color, value, [](const ColorPoint & p) { return p.g; }));
  result.b = float(Interpolate(m_Color, value, [](const ColorPoint & p) { return p.b; }));
  result.alpha = float(Interpolate(m_Opacity, value, [](const OpacityPoint & p) { return p.alpha; }));
  return result;
}

double
TransferFunction::MaxOpacity(double low, double high) const
{
  const auto opacity = [&](double v) { return Interpolate(m_Opacity, v, [](const OpacityPoint & p) { return p.alpha; }); };
  double     highest = std::max(opacity(low), opacity(high));
  for (const OpacityPoint & p : m_Opacity)
  {
    if (p.value > low && p.value < high)
    {
      highest = std::max(highest, p.alpha);
    }
  }
  return highest;
}

TransferFunction
TransferFunction::FromJson(const std::string & text)
{
  try
  {
    const nlohmann::json      j = nlohmann::json::parse(text);
    std::vector<ColorPoint>   color;
    std::vector<OpacityPoint> opacity;
    for (const auto & p : j.at("color"))
    {
      if (p.size() != 4)
      {
        throw TransferFunctionError(TransferFunctionErrorCode::Shape, "each colour point is [value, r, g, b]");
      }
      color.push_back({ p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), p[3].get<double>() });
    }
    for (const auto & p : j.at("opacity"))
    {
      if (p.size() != 2)
      {
        throw TransferFunctionError(TransferFunctionErrorCode::Shape, "each opacity point is [value, opacity per mm]");
      }
      opacity.push_back({ p[0].get<double>(), p[1].get<double>() });
    }
    TransferFunction tf(j.value("name", std::string()), std::move(color), std::move(opacity));
    const std::string space = j.value("colorSpace", std::string("linear"));
    if (space != "linear" && space != "display")
    {
      throw TransferFunctionError(TransferFunctionErrorCode::UnknownName, "colorSpace is \"linear\" or \"display\", not \"" + space + "\"");
    }
    tf.SetDisplayColors(space == "display");
    if (j.contains("shading"))
    {
      const auto &  s = j["shading"];
      PresetShading shading;
      Lighting &    l = shading.lighting;
      shading.shade = s.at("shade").get<bool>();
      l.ambient = s.value("ambient", l.ambient);
      l.diffuse = s.value("diffuse", l.diffuse);
      l.specular = s.value("specular", l.specular);
      l.specularPower = s.value("specularPower", l.specularPower);
      CheckLighting(l, "shading");
      tf.SetShading(shading);
    }
    return tf;
  }
  catch (const nlohmann::json::parse_error & e)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Syntax, std::string("transfer function JSON: ") + e.what());
  }
  catch (const nlohmann::json::exception & e)
  {
    throw TransferFunctionError(TransferFunctionErrorCode::Shape, std::string("transfer function JSON: ") + e.what());
  }
  catch (const TransferFunctionError & e)
  {
    throw e.In("transfer function");
  }
}

std::string
TransferFunction::ToJson() const
{
  nlohmann::json j;
  j["name"] = m_Name;
  j["color"] = nlohmann::json::array();
  for (const ColorPoint & c : m_Color)
  {
    j["color"].push_back({ c.value, c.r, c.g, c.b });
  }
  j["opacity"] = nlohmann::json::array();
  for (const OpacityPoint & o : m_Opacity)
  {
    j["opacity"].push_back({ o.value, o.alpha });
  }
  if (m_DisplayColors)
  {
    j["colorSpace"] = "display";
  }
  if (m_Shading)
  {
    const Lighting & l = m_Shading->lighting;
    j["shading"] = { { "shade", m_Shading->shade },        { "ambient", l.ambient },
                     { "diffuse", l.diffuse },             { "specular", l.specular },
                     { "specularPower", l.specularPower } };
  }
  return j.dump(2);
}

Compositing
TransferFunction::IntendedCompositing() const
{
  const auto endsWith = [&](const std::string & suffix) {
    return m_Name.size() >= suffix.size() && m_Name.compare(m_Name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith("-MIP") ? Compositing::Maximum : endsWith("-MinIP") ? Compositing::Minimum : Compositing::Emission;
}

TransferFunction
TransferFunction::Load(const std::string & path)
{
  const auto colon = path.rfind(".xml:");
  if (colon != std::string::npos)
  {
    const std::string file = path.substr(0, colon + 4);
    try
    {
      return FromSlicerPresets(ReadText(file), path.substr(colon + 5));
    }
    catch (const TransferFunctionError & e)
    {
      throw e.In(file);
    }
  }
  try
  {
    return FromJson(ReadText(path));
  }
  catch (const TransferFunctionError & e)
  {
    throw std::string(e.what()).rfind(path, 0) == 0 ? e : e.In(path);
  }
}

TransferFunction
TransferFunction::FromSlicerPresets(const std::string & xml, const std::string & name)
{
  // Slicer's presets.xml holds one <VolumeProperty name="..." .../> element per preset.
  for (std::size_t at = xml.find("<VolumeProperty"); at != std::string::npos; at = xml.find("<VolumeProperty", at + 1))
  {
    const std::string element = xml.substr(at, xml.find('>', at) - at);
    if (element.find("name=\"" + name + "\"") == std::string::npos)
    {
      continue;
    }
    const std::vector<double> opacityList = SlicerList(element, "scalarOpacity", name);
    const std::vector<double> colorList = SlicerList(element, "colorTransfer", name);
    if (opacityList.size() % 2 != 0 || colorList.size() % 4 != 0)
    {
      throw TransferFunctionError(TransferFunctionErrorCode::Shape, "Slicer preset " + name + ": lists of the wrong shape");
    }
    std::vector<OpacityPoint> opacity;
    for (std::size_t n = 0; n < opacityList.size(); n += 2)
    {
      opacity.push_back({ opacityList[n], opacityList[n + 1] });
    }
    std::vector<ColorPoint> color;
    for (std::size_t n = 0; n < colorList.size(); n += 4)
    {
      color.push_back({ colorList[n], colorList[n + 1], colorList[n + 2], colorList[n + 3] });
    }
    TransferFunction tf(name, std::move(color), std::move(opacity));
    tf.SetDisplayColors(true); // VTK composites and shades them as display values
    if (const std::optional<double> shade = SlicerNumber(element, "shade", name))
    {
      PresetShading shading;
      shading.shade = *shade != 0;
      Lighting & l = shading.lighting;
      l.ambient = SlicerNumber(element, "ambient", name).value_or(l.ambient);
      l.diffuse = SlicerNumber(element, "diffuse", name).value_or(l.diffuse);
      l.specular = SlicerNumber(element, "specular", name).value_or(l.specular);
      l.specularPower = SlicerNumber(element, "specularPower", name).value_or(l.specularPower);
      CheckLighting(l, "Slicer preset " + name);
      tf.SetShading(shading);
    }
    return tf;
  }
  throw TransferFunctionError(TransferFunctionErrorCode::UnknownName, "no Slicer preset named " + name);
}

TransferFunctionTable::TransferFunctionTable(const TransferFunction & tf, const StoredValueEncoding & encoding,
                                             int lowStored, int highStored)
  : m_Low(lowStored)
  , m_High(std::max(lowStored, highStored))
  , m_DisplayColors(tf.DisplayColors())
{
  m_Entries.resize(std::size_t(m_High - m_Low + 1));
  bool anyOpacity = false;
  for (int s = m_Low; s <= m_High; ++s)
  {
    const ColorOpacity c = tf.Evaluate(encoding.rescaleSlope * s + encoding.rescaleIntercept);
    const double       alpha = std::min(double(c.alpha), kMaxOpacity);
    m_Entries[std::size_t(s - m_Low)] = { c.r, c.g, c.b, float(-std::log1p(-alpha)) };
    anyOpacity = anyOpacity || alpha > 0;
  }
  // A TF whose opacity lies only between the values the volume can hold (teeth finer than its
  // step) would render blank: say so rather than show nothing.
  const double lowValue = encoding.rescaleSlope * m_Low + encoding.rescaleIntercept;
  const double highValue = encoding.rescaleSlope * m_High + encoding.rescaleIntercept;
  if (!anyOpacity && tf.MaxOpacity(std::min(lowValue, highValue), std::max(lowValue, highValue)) > 0)
  {
    std::ostringstream text;
    text << "transfer function " << (tf.Name().empty() ? std::string("(unnamed)") : tf.Name())
         << ": its opacity lies only between the values the volume holds (steps of " << std::abs(encoding.rescaleSlope)
         << " from " << lowValue << " to " << highValue << "), so nothing would show; give its points at least that far apart";
    throw TransferFunctionError(TransferFunctionErrorCode::OutOfRange, text.str());
  }
}

} // namespace tfad
