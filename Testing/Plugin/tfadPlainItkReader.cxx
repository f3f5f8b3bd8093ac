// A plain ITK program: it links ITK only and knows nothing of TFAD. It reads any image file
// ITK can read and prints its size and the sum of its voxels. With ITK_AUTOLOAD_PATH naming
// TFAD's plugin folder it reads `.tfad` files too (Testing/Plugin/CMakeLists.txt).
#include <itkImage.h>
#include <itkImageFileReader.h>

#include <iostream>
#include <numeric>

int
main(int argc, char * argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: tfadPlainItkReader IMAGE\n";
    return 2;
  }
  using Image = itk::Image<short, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(argv[1]);
  try
  {
    reader->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cerr << "tfadPlainItkReader: " << e.GetDescription() << '\n';
    return 1;
  }
  const Image * image = reader->GetOutput();
  const auto    size = image->GetLargestPossibleRegion().GetSize();
  const long long sum = std::accumulate(image->GetBufferPointer(),
                                        image->GetBufferPointer() + image->GetLargestPossibleRegion().GetNumberOfPixels(),
                                        0LL);
  std::cout << reader->GetImageIO()->GetNameOfClass() << ' ' << size[0] << 'x' << size[1] << 'x' << size[2] << " sum "
            << sum << '\n';
  return 0;
}
