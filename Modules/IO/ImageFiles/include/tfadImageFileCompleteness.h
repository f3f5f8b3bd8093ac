#ifndef tfadImageFileCompleteness_h
#define tfadImageFileCompleteness_h

#include <cstdint>
#include <string>

namespace tfad
{
/** \brief Refuses an image file that does not hold the voxels its header announces.
 *
 * ITK's NIfTI and MetaImage readers accept a truncated file and leave the missing voxels
 * as whatever memory held; their writers report neither a full disk nor a file size limit.
 * This reads the file's own header and counts the voxel bytes that follow it: the file size
 * for .nii and uncompressed .mha/.mhd (or the .raw they name), the stored compressed size for
 * compressed MetaImage, the whole decompressed stream for .nii.gz (a damaged or cut gzip
 * stream is refused too), and for NRRD (.nrrd, .nhdr) the raw bytes, the gzip stream counted up
 * to what is needed (a gzip bomb is not inflated past it), or a lower bound for text and hex.
 * `voxelBytes` is what the header's size and type need (ITK's ImageIO::GetImageSizeInBytes()).
 * All this runs before ITK allocates the image.
 * Throws std::runtime_error "<path>: <problem>".
 */
void RequireCompleteImageFile(const std::string & path, std::uint64_t voxelBytes);

} // namespace tfad

#endif
