// Renders a .tfad sidecar from an ITK application: reads its geometry through
// itk::ImageFileReader (TFAD's ImageIO registers itself when the program links
// TFAD::ITKBridge), lets the transfer function and the viewpoint choose per block what to
// decode, ray casts the result and writes it as an sRGB PNG with itk::ImageFileWriter.
#include "tfadAdaptiveDecompressionImageFilter.h"
#include "tfadCamera.h"
#include "tfadItkImageAdapters.h"
#include "tfadRayCastImageFilter.h"
#include "tfadRgbaToSrgbImageFilter.h"

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>

#include <iostream>

int
main(int argc, char * argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: ReadSelectRender VOLUME.tfad TRANSFER-FUNCTION.json OUTPUT.png\n";
    return 2;
  }
  try
  {
    auto volume = itk::ImageFileReader<itk::Image<short, 3>>::New();
    volume->SetFileName(argv[1]);
    volume->UpdateOutputInformation(); // the header only: geometry and the sidecar's tags
    const tfad::TransferFunction tf = tfad::TransferFunction::Load(argv[2]);
    const tfad::Camera camera = tfad::Camera::Orbit(tfad::GeometryOf(*volume->GetOutput()), 30, 15, 0, 1.5);

    auto select = tfad::AdaptiveDecompressionImageFilter::New();
    select->SetFileName(argv[1]);
    select->SetTransferFunction(tf);
    select->SetLodSettings({ tfad::LodScheme::Fast, 15, tfad::OcclusionMode::Auto, {} });
    select->SetViewDirection(tfad::ToItkVector(camera.ViewDirection()));

    auto cast = tfad::RayCastImageFilter::New();
    cast->SetInput(select->GetOutput());
    cast->SetTransferFunction(tf);
    cast->SetCamera(camera);

    auto display = tfad::RgbaToSrgbImageFilter::New();
    display->SetInput(cast->GetOutput());
    auto writer = itk::ImageFileWriter<tfad::RgbaToSrgbImageFilter::OutputImageType>::New();
    writer->SetInput(display->GetOutput());
    writer->SetFileName(argv[3]);
    writer->Update();
    std::cout << "read " << select->GetOutcome().achievedRatio << ":1 of " << argv[1] << ", wrote " << argv[3] << '\n';
  }
  catch (const std::exception & e)
  {
    std::cerr << "ReadSelectRender: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
