#include "render/RgbaImage.h"

#include "core/Error.h"
#include "io/AtomicFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <filesystem>

namespace sf::render {

void writePng(const RgbaImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height * 4)
    throwBadUsage("render: cannot write an empty or inconsistent image to " + path);
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<uint8_t*>(data->GetScalarPointer());
  const size_t row = size_t(image.width) * 4;
  for (int y = 0; y < image.height; ++y)  // VTK images start at the bottom row
    std::copy_n(&image.pixels[size_t(image.height - 1 - y) * row], row, out + size_t(y) * row);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
    throw Error(ErrorKind::Internal, "PNG encoding failed", path);
  io::AtomicFile file(path);
  file.write(bytes->GetPointer(0), size_t(bytes->GetNumberOfValues()));
  file.commit();
}

RgbaImage readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throwBadInput(path, "no such PNG file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throwBadInput(path, "not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  if (dims[0] <= 0 || dims[1] <= 0 || data->GetScalarType() != VTK_UNSIGNED_CHAR ||
      components < 1 || components > 4)
    throwBadInput(path, "unsupported PNG (need 8-bit grey, RGB or RGBA)");
  RgbaImage image{dims[0], dims[1], {}};
  image.pixels.resize(size_t(dims[0]) * dims[1] * 4);
  const auto* in = static_cast<const uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const uint8_t* p = in + (size_t(dims[1] - 1 - y) * dims[0] + x) * components;
      uint8_t* q = image.at(x, y);
      const bool grey = components <= 2;
      q[0] = p[0];
      q[1] = grey ? p[0] : p[1];
      q[2] = grey ? p[0] : p[2];
      q[3] = components == 4 ? p[3] : components == 2 ? p[1] : 255;
    }
  return image;
}

}  // namespace sf::render
