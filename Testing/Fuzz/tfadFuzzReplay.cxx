// Replays a fuzz target's corpus without libFuzzer (any compiler): runs the target's entry point
// on every file of the folders and files given, in name order, and says how many. A crash, a
// sanitizer report (in the sanitizer build) or an abort by the target is the test's failure.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int * argc, char *** argv) __attribute__((weak));

int
main(int argc, char ** argv)
{
  if (LLVMFuzzerInitialize != nullptr)
  {
    LLVMFuzzerInitialize(&argc, &argv);
  }
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int k = 1; k < argc; ++k)
  {
    if (fs::is_directory(argv[k]))
    {
      for (const auto & entry : fs::recursive_directory_iterator(argv[k]))
      {
        if (entry.is_regular_file())
        {
          inputs.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(argv[k]))
    {
      inputs.emplace_back(argv[k]);
    }
    else
    {
      std::cerr << argv[k] << ": no such corpus file or folder\n";
      return 1;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path & input : inputs)
  {
    std::ifstream                   in(input, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return inputs.empty() ? 1 : 0;
}
