/**
 * surftrack_compare_image IMAGE.png BASELINE.png OUTPUT_DIR [THRESHOLD]
 *
 * Compares IMAGE.png with BASELINE.png by vtkTesting's regression test (vtkImageDifference;
 * default threshold 0.15, VTK's). Exit status 0 when they match, 1 when they differ or the
 * baseline is missing (vtkTesting then writes the image, and for a difference its .diff.png, to
 * OUTPUT_DIR, which is created), 2 on bad usage.
 */
#include "vtkNew.h"
#include "vtkTesting.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 4 || argc > 5)
  {
    std::cerr << "usage: surftrack_compare_image IMAGE.png BASELINE.png OUTPUT_DIR [THRESHOLD]\n";
    return 2;
  }
  const std::string image = argv[1];
  const std::string baseline = std::filesystem::absolute(argv[2]).string();
  const std::string output = argv[3];
  const double threshold = argc == 5 ? std::atof(argv[4]) : 0.15;
  if (!std::filesystem::exists(image))
  {
    std::cerr << "surftrack_compare_image: no image '" << image << "'\n";
    return 1;
  }
  if (!std::filesystem::exists(baseline))
  {
    std::cerr << "surftrack_compare_image: no baseline '" << baseline << "' (look at '" << image
              << "' and copy it there if it is right)\n";
    return 1;
  }
  std::filesystem::create_directories(output);
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(output.c_str());
  return testing->RegressionTest(image, threshold) == vtkTesting::PASSED ? 0 : 1;
}
