#ifndef tfadTransferFunction_h
#define tfadTransferFunction_h

#include "tfadAppearance.h"
#include "tfadTransferFunctionError.h"
#include "tfadStoredValueEncoding.h"

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tfad
{
/** Colour (linear RGB in [0, 1]) and opacity per millimetre of ray. */
struct ColorOpacity
{
  float r = 0;
  float g = 0;
  float b = 0;
  float alpha = 0; ///< opacity of a 1 mm segment

  bool operator==(const ColorOpacity & o) const { return r == o.r && g == o.g && b == o.b && alpha == o.alpha; }
};

/** \brief A transfer function: modality value (HU) -> colour and opacity, piecewise linear.
 *
 * Colour and opacity have their own control points; between points they interpolate
 * linearly, beyond the ends they hold the end values. Opacity is per millimetre of ray, as
 * VTK and 3D Slicer take a scalar opacity with unit distance 1 mm.
 */
class TransferFunction
{
public:
  struct ColorPoint
  {
    double value;
    double r, g, b;
  };
  struct OpacityPoint
  {
    double value;
    double alpha;
  };

  TransferFunction() = default;
  /** Points are sorted by value; throws TransferFunctionError (OutOfRange) for colours or
   *  opacities out of [0, 1], values beyond 1e7 in magnitude, no points or more than 100000. */
  TransferFunction(std::string name, std::vector<ColorPoint> color, std::vector<OpacityPoint> opacity);

  const std::string &               Name() const { return m_Name; }
  /** The shading the TF's source asks for (a Slicer preset's), or none: then the scene decides. */
  const std::optional<PresetShading> & Shading() const { return m_Shading; }
  void                                SetShading(std::optional<PresetShading> shading) { m_Shading = shading; }
  /** \brief True when the colours are display (sRGB-encoded) values, as a 3D Slicer preset's.
   *
   * VTK, and so Slicer, composites and shades a preset's colours as they are, display values;
   * TFAD composites linear light. A ray through display colours is composited and shaded in
   * display values, as VTK does, and its pixel decoded to linear light once at the end, so the
   * image shows what VTK shows (docs/TransferFunctionFormat.md). False: linear colours. */
  bool DisplayColors() const { return m_DisplayColors; }
  void SetDisplayColors(bool display) { m_DisplayColors = display; }
  /** How the TF is meant to be composited: Maximum for Slicer's MIP presets (their names end in
   *  "-MIP"; Slicer keeps the blend mode in the view, not the preset), else Emission. */
  Compositing IntendedCompositing() const;
  const std::vector<ColorPoint> &   Color() const { return m_Color; }
  const std::vector<OpacityPoint> & Opacity() const { return m_Opacity; }

  ColorOpacity Evaluate(double value) const;
  /** The largest opacity over [low, high] (the points inside and both ends). */
  double MaxOpacity(double low, double high) const;

  /** The JSON format of docs/TransferFunctionFormat.md. Throws TransferFunctionError naming the problem. */
  static TransferFunction FromJson(const std::string & text);
  std::string             ToJson() const;
  /** A TF file: JSON, or "presets.xml:NAME" for a 3D Slicer volume rendering preset. */
  static TransferFunction Load(const std::string & path);
  /** The VolumeProperty `name` of a 3D Slicer presets.xml: scalarOpacity and colorTransfer lists,
   *  and shade, ambient, diffuse, specular, specularPower as its Shading(). */
  static TransferFunction FromSlicerPresets(const std::string & xml, const std::string & name);

private:
  std::string                  m_Name;
  std::vector<ColorPoint>      m_Color;
  std::vector<OpacityPoint>    m_Opacity;
  std::optional<PresetShading> m_Shading;
  bool                         m_DisplayColors = false;
};

/** \brief A transfer function sampled at every stored value of a volume's range.
 *
 * Entry s - low holds the TF at the modality value slope * s + intercept, with the opacity
 * as an extinction coefficient tau (per mm): a segment of length d has opacity
 * 1 - exp(-tau d), which is the TF's per-millimetre opacity corrected for the step.
 */
class TransferFunctionTable
{
public:
  struct Entry
  {
    float r, g, b; ///< colour
    float tau;     ///< extinction per mm
  };

  /** Throws TransferFunctionError (OutOfRange) when the TF has opacity over the range only
   *  between its stored values (finer than their step): the render would be blank. */
  TransferFunctionTable(const TransferFunction & tf, const StoredValueEncoding & encoding, int lowStored, int highStored);

  int                        Low() const { return m_Low; }
  int                        High() const { return m_High; }
  const Entry &              operator[](int stored) const { return m_Entries[std::size_t(stored - m_Low)]; }
  const std::vector<Entry> & Entries() const { return m_Entries; }
  /** The TF's DisplayColors(): the entries' colours are display values. */
  bool                       DisplayColors() const { return m_DisplayColors; }
  /** Opacity of a segment of `length` mm with extinction tau. */
  static double SegmentOpacity(double tau, double length) { return 1.0 - std::exp(-tau * length); }

private:
  int                m_Low;
  int                m_High;
  std::vector<Entry> m_Entries;
  bool               m_DisplayColors;
};

} // namespace tfad

#endif
