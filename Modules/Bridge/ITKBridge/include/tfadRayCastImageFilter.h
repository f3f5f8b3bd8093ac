#ifndef tfadRayCastImageFilter_h
#define tfadRayCastImageFilter_h

#include "tfadCamera.h"
#include "tfadRayCaster.h"
#include "tfadStoredValueEncoding.h"
#include "tfadTransferFunction.h"

#include <itkImage.h>
#include <itkImageToImageFilter.h>
#include <itkRGBAPixel.h>

#include <atomic>
#include <memory>
#include <optional>

namespace tfad
{
class SharedProgress;
class VolumeRenderer;

/** \class RayCastImageFilter
 * \brief Direct volume rendering of a 3D image of stored values into a 2D RGBA image.
 *
 * A thin ITK adapter over tfad::VolumeRenderer: the input's spacing, origin and direction
 * place it in physical space; the camera (eye, target, view up, orthographic field height
 * or perspective view angle), the transfer function (applied to slope * stored + intercept
 * of the encoding) and the sampling settings say what to render. The output is
 * premultiplied linear RGBA, Size[0] x Size[1] pixels, row 0 at the top (see
 * RgbaToSrgbImageFilter for display). The pixel types are fixed by the renderer's core
 * (int16 stored values in, float RGBA out). The output's requested region is rendered, no
 * more; every ray may cross every voxel, so the whole input is requested. Multi-threaded
 * over regions with ITK's work units; the image is identical for any number of them. No
 * pointer into the input is kept after an update.
 *
 * The encoding defaults to the one a `.tfad` read puts into the input's meta-data
 * dictionary ("tfad.RescaleSlope", ...; TFADImageIO), else to stored values as they are.
 */
class RayCastImageFilter
  : public itk::ImageToImageFilter<itk::Image<std::int16_t, 3>, itk::Image<itk::RGBAPixel<float>, 2>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(RayCastImageFilter);

  using Self = RayCastImageFilter;
  using Superclass = itk::ImageToImageFilter<itk::Image<std::int16_t, 3>, itk::Image<itk::RGBAPixel<float>, 2>>;
  using Pointer = itk::SmartPointer<Self>;
  using ConstPointer = itk::SmartPointer<const Self>;
  using InputImageType = itk::Image<std::int16_t, 3>;
  using OutputImageType = itk::Image<itk::RGBAPixel<float>, 2>;
  using OutputImageRegionType = OutputImageType::RegionType;
  using SizeType = OutputImageType::SizeType;
  using PointType = itk::Point<double, 3>;
  using VectorType = itk::Vector<double, 3>;

  itkNewMacro(Self)
  itkTypeMacro(RayCastImageFilter, ImageToImageFilter)

  void SetTransferFunction(const TransferFunction & tf);
  void SetEncoding(const StoredValueEncoding & encoding);
  /** Eye, target, view up, projection, field height and view angle of a camera of the core. */
  void SetCamera(const Camera & camera);

  itkSetMacro(EyePosition, PointType);
  itkGetConstMacro(EyePosition, PointType);
  itkSetMacro(TargetPosition, PointType);
  itkGetConstMacro(TargetPosition, PointType);
  itkSetMacro(ViewUp, VectorType);
  itkGetConstMacro(ViewUp, VectorType);
  /** Perspective projection with ViewAngle (degrees, vertical); else orthographic with FieldHeight (mm). */
  itkSetMacro(Perspective, bool);
  itkGetConstMacro(Perspective, bool);
  itkBooleanMacro(Perspective);
  itkSetClampMacro(FieldHeight, double, 1e-6, itk::NumericTraits<double>::max());
  itkGetConstMacro(FieldHeight, double);
  itkSetClampMacro(ViewAngle, double, 1.0, 170.0);
  itkGetConstMacro(ViewAngle, double);

  /** Output image size in pixels (default 512 x 512). */
  itkSetMacro(Size, SizeType);
  itkGetConstMacro(Size, SizeType);
  /** Sampling step along rays, mm (default 0.5). */
  itkSetClampMacro(Step, double, 1e-6, itk::NumericTraits<double>::max());
  itkGetConstMacro(Step, double);
  itkSetMacro(PreIntegration, bool);
  itkGetConstMacro(PreIntegration, bool);
  itkBooleanMacro(PreIntegration);
  /** A ray stops at this opacity; 1 never stops early (default: RenderSettings'). */
  itkSetClampMacro(EarlyTermination, double, 0.0, 1.0);
  itkGetConstMacro(EarlyTermination, double);
  itkSetMacro(EmptySpaceSkipping, bool);
  itkGetConstMacro(EmptySpaceSkipping, bool);
  itkBooleanMacro(EmptySpaceSkipping);
  itkSetMacro(Shading, bool);
  itkGetConstMacro(Shading, bool);
  itkBooleanMacro(Shading);
  /** The Phong coefficients of the shading (default: TFAD's 0.3, 0.7, 0.2, 40). */
  itkSetMacro(Lighting, Lighting);
  itkGetConstMacro(Lighting, Lighting);
  /** Emission (default), MIP or MinIP. */
  itkSetEnumMacro(Compositing, Compositing);
  itkGetEnumMacro(Compositing, Compositing);
  /** Rays per packet: 16 (AVX-512) or 8 (AVX2); 0 (default): the widest the CPU has. */
  itkSetMacro(PacketLanes, unsigned);
  itkGetConstMacro(PacketLanes, unsigned);

protected:
  RayCastImageFilter();
  ~RayCastImageFilter() override;

  void GenerateOutputInformation() override;
  void GenerateInputRequestedRegion() override;
  void BeforeThreadedGenerateData() override;
  void DynamicThreadedGenerateData(const OutputImageRegionType & region) override;
  void AfterThreadedGenerateData() override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  TransferFunction                    m_TransferFunction;
  std::optional<StoredValueEncoding>  m_Encoding; ///< unset: from the input's dictionary
  PointType                           m_EyePosition;
  PointType                           m_TargetPosition;
  VectorType                          m_ViewUp;
  bool                                m_Perspective = false;
  double                              m_FieldHeight = 400;
  double                              m_ViewAngle = 30;
  SizeType                            m_Size;
  double                              m_Step = RenderSettings{}.step;
  bool                                m_PreIntegration = RenderSettings{}.preIntegration;
  double                              m_EarlyTermination = RenderSettings{}.earlyTermination;
  bool                                m_EmptySpaceSkipping = RenderSettings{}.emptySpaceSkipping;
  bool                                m_Shading = RenderSettings{}.shading;
  Lighting                            m_Lighting;
  Compositing                         m_Compositing = Compositing::Emission;
  unsigned                            m_PacketLanes = RenderSettings{}.packetLanes;
  Camera                              m_Camera; ///< of the members above, for the update in progress
  std::unique_ptr<VolumeRenderer>     m_Renderer;
  std::unique_ptr<SharedProgress>     m_Progress;
  std::atomic<std::size_t>            m_PixelsDone{ 0 };
};

} // namespace tfad

#endif
