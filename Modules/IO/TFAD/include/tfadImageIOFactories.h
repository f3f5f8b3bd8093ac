#ifndef tfadImageIOFactories_h
#define tfadImageIOFactories_h

namespace tfad
{
/** Registers the ITK ImageIO factories TFAD reads and writes through (TFAD's own sidecar,
 *  NRRD, MetaImage, NIfTI, GDCM), so itk::ImageFileReader/Writer pick them by file name.
 *  Safe to call more than once. */
void RegisterImageIOFactories();

} // namespace tfad

#endif
