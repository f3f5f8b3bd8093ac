#ifndef tfadImageOutput_h
#define tfadImageOutput_h

#include "tfadItkImageAdapters.h"
#include "tfadStoredValueEncoding.h"

#include <string>
#include <vector>

namespace tfad::cli
{
/** The endings of the image files `WriteImageFile` can write: .nrrd, .mha, .mhd (with its .raw), .nii, .nii.gz. */
const std::vector<std::string> & WritableImageExtensions();
/** The files an image output makes: the path, and for .mhd the .raw beside it. */
std::vector<std::string> ImageFileOutputs(const std::string & path);
/** True for the image files `WriteImageFile` can write. */
bool IsWritableImageFile(const std::string & path);
/** Throws std::runtime_error naming the file unless IsWritableImageFile. */
void RequireWritableImageFile(const std::string & path);

/** \brief Writes stored values through ITK, atomically.
 *
 * With `modalityValues`, slope * stored + intercept is written: as int16 when those are
 * whole numbers that fit, else as float. Throws std::runtime_error naming the file.
 */
void WriteImageFile(const StoredImage & image, const StoredValueEncoding & encoding, bool modalityValues,
                    const std::string & path);

} // namespace tfad::cli

#endif
