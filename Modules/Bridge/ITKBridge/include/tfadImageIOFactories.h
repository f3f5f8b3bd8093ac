#ifndef tfadImageIOFactories_h
#define tfadImageIOFactories_h

namespace tfad
{
/** Registers the ITK ImageIO factories the command line reads and writes through besides
 *  TFAD's own (NRRD, MetaImage, NIfTI, GDCM), so itk::ImageFileReader/Writer pick them by
 *  file name; TFAD's sidecar IO registers itself. Safe to call more than once. */
void RegisterImageIOFactories();

} // namespace tfad

#endif
