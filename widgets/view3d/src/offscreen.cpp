// Off-screen rendering and PNG output, shared by the widget's grabImage() and renderForceNetworkPng().
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "elaston/view3d/display.h"
#include "scene.h"

namespace elaston::view3d::detail {

void checkImageSize(const char* what, int width, int height) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw std::runtime_error(std::string(what) + ": image size " + std::to_string(width) + " x " +
                             std::to_string(height) + " is out of range: accepted [16, 16384] on each side");
}

std::vector<unsigned char> renderOffscreen(Scene& scene, int width, int height) {
  checkImageSize("off-screen render", width, height);
  requireDisplay("off-screen render");
  auto win = vtkSmartPointer<vtkRenderWindow>::New();
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(width, height);
  win->AddRenderer(scene.renderer());
  scene.renderer()->ResetCameraClippingRange();
  win->Render();

  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3] = {0, 0, 0};
  img->GetDimensions(dims);
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetScalars());
  if (dims[0] != width || dims[1] != height || !scalars || scalars->GetNumberOfComponents() != 3) {
    win->Finalize();
    win->RemoveRenderer(scene.renderer());
    throw std::runtime_error("off-screen render: the window gave an image of the wrong size or format");
  }
  // VTK's rows run from the bottom; ours from the top.
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  const unsigned char* src = scalars->GetPointer(0);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(rgb.data() + static_cast<std::size_t>(height - 1 - y) * row,
                src + static_cast<std::size_t>(y) * row, row);
  // Release the scene's graphics resources while this window's context still exists.
  win->Finalize();
  win->RemoveRenderer(scene.renderer());
  return rgb;
}

void writePngAtomically(const std::string& path, const std::vector<unsigned char>& rgb, int width,
                        int height) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};
  const fs::path target(path);
  if (target.filename().empty()) throw std::runtime_error("cannot write PNG '" + path + "': not a file name");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write PNG '" + path + "': folder '" + dir.string() + "' does not exist");
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on a chain of string + at -O3.
  std::string tmpName(".");
  tmpName.append(target.filename().string());
  tmpName.append(".tmp-");
  tmpName.append(std::to_string(::getpid()));
  tmpName.push_back('-');
  tmpName.append(std::to_string(counter++));
  const fs::path tmp = dir / tmpName;

  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(width, height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(dst + static_cast<std::size_t>(height - 1 - y) * row,
                rgb.data() + static_cast<std::size_t>(y) * row, row);
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(img);
  writer->SetFileName(tmp.c_str());
  writer->Write();
  const bool ok = writer->GetErrorCode() == 0 && fs::exists(tmp, ec) && fs::file_size(tmp, ec) > 0;
  if (!ok) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write PNG '" + path +
                             "': the PNG writer failed (disk full or no permission?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(tmp, ignore);
    throw std::runtime_error("cannot write PNG '" + path + "': " + ec.message());
  }
}

}  // namespace elaston::view3d::detail
