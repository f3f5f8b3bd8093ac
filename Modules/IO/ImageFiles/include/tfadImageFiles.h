#ifndef tfadImageFiles_h
#define tfadImageFiles_h

#include "tfadAtomicFile.h"
#include "tfadDisplayColor.h"
#include "tfadRgbaImage.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tfad
{
/** Writes float RGBA OpenEXR (linear, premultiplied), atomically; throws std::runtime_error naming the file. */
void WriteExr(const RgbaImage & image, const std::string & path);
/** The same into `file`'s temporary, for outputs that must appear together: the caller commits. */
void WriteExr(const RgbaImage & image, AtomicFile & file);
/** Reads the R, G, B, A channels of an OpenEXR file (A = 1 if absent). */
RgbaImage ReadExr(const std::string & path);

/** Writes an 8-bit sRGB PNG of the image composited over `background` (linear RGB), atomically. */
void WritePng(const RgbaImage & image, const std::array<double, 3> & background, const std::string & path);
void WritePng(const RgbaImage & image, const std::array<double, 3> & background, AtomicFile & file);
/** Writes 8-bit RGB pixels (already encoded for display) as a PNG, atomically. */
void WritePngRgb8(const std::vector<unsigned char> & rgb, std::size_t width, std::size_t height, const std::string & path);
void WritePngRgb8(const std::vector<unsigned char> & rgb, std::size_t width, std::size_t height, AtomicFile & file);

/** "OpenEXR 3.1.5, libpng 1.6.39, zlib 1.2.13": the libraries these files are written with, as linked. */
std::string ImageLibraryVersions();

} // namespace tfad

#endif
