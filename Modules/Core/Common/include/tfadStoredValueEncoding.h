#ifndef tfadStoredValueEncoding_h
#define tfadStoredValueEncoding_h

#include <cstdint>
#include <optional>
#include <string>

namespace tfad
{
/** \brief How a series stores its pixel values: the DICOM Image Pixel and rescale attributes.
 *
 * Stored values are what TFAD keeps losslessly; modality values (HU for CT) are
 * slope * stored + intercept.
 */
struct StoredValueEncoding
{
  int                 bitsAllocated = 16;
  int                 bitsStored = 12;
  int                 highBit = 11;
  bool                isSigned = false; ///< PixelRepresentation 1
  double              rescaleSlope = 1.0;
  double              rescaleIntercept = -1024.0;
  std::optional<int>  paddingValue;     ///< PixelPaddingValue, a stored value
  std::string         rescaleType = "HU";

  /** 12 bits stored, unsigned, intercept -1024: the usual CT encoding. */
  static StoredValueEncoding UnsignedCT12();
  /** 16 bits signed, intercept 0, padding -2000 outside the field of view. */
  static StoredValueEncoding SignedCT16WithPadding();
  /** Values as they are: 16 bits signed, slope 1, intercept 0, no rescale type, no padding. */
  static StoredValueEncoding PlainInt16();
  /** The same rescale and padding with the values stored in 16 signed bits (allocated, stored). */
  StoredValueEncoding AsInt16() const;

  int  SmallestStoredValue() const { return isSigned ? -(1 << (bitsStored - 1)) : 0; }
  int  LargestStoredValue() const { return isSigned ? (1 << (bitsStored - 1)) - 1 : (1 << bitsStored) - 1; }
  /** The stored value nearest to a modality value, clamped to what bitsStored can hold. */
  std::int16_t StoredFromModality(double value) const;
};

/** Bounds of the rescale a scanner writes (CT: slope 1, intercept -1024; PET: small slopes):
 *  beyond them modality values leave float's precision or range (RescaleSlope 1e308 gives
 *  infinities). */
constexpr double kMaximumRescaleSlope = 1e6;
constexpr double kMinimumRescaleSlope = 1e-9; ///< in magnitude
constexpr double kMaximumRescaleIntercept = 1e9;

/** What is wrong with an encoding's rescale, or empty: the slope finite, not 0 and within the
 *  bounds above in magnitude, the intercept finite and within its bound. */
std::string RescaleProblem(const StoredValueEncoding & encoding);

} // namespace tfad

#endif
