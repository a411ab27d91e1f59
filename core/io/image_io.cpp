#include "core/io/image_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace mien {

namespace {
std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string encodePng(const std::string& path, int size, png_uint_32 format, const void* pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(size);
  image.height = static_cast<png_uint_32>(size);
  image.format = format;
  png_alloc_size_t bytes = 0;
  if (!png_image_write_to_memory(&image, nullptr, &bytes, 0, pixels, 0, nullptr))
    throw IoError(path, std::string("PNG encoder: ") + image.message);
  std::string out(bytes, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &bytes, 0, pixels, 0, nullptr))
    throw IoError(path, std::string("PNG encoder: ") + image.message);
  out.resize(bytes);
  return out;
}

std::string encodeExr(const std::string& path, int size, const std::vector<float>& data, int channels) {
  try {
    Imf::StdOSStream stream;
    Imf::Header header(size, size);
    header.compression() = Imf::ZIP_COMPRESSION;
    const char* names[3] = {"R", "G", "B"};
    Imf::FrameBuffer frame;
    const size_t xStride = sizeof(float) * static_cast<size_t>(channels), yStride = xStride * static_cast<size_t>(size);
    char* base = reinterpret_cast<char*>(const_cast<float*>(data.data()));
    for (int c = 0; c < channels; ++c) {
      const char* name = channels == 1 ? "Y" : names[c];
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame.insert(name, Imf::Slice(Imf::FLOAT, base + sizeof(float) * static_cast<size_t>(c), xStride, yStride));
    }
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(size);
    }  // the file is complete once closed
    return stream.str();
  } catch (const std::exception& e) {
    throw IoError(path, std::string("OpenEXR: ") + e.what());
  }
}
}  // namespace

double writeDetailMap(const std::string& path, const DetailMaps& maps, DetailMapKind kind) {
  const std::string ext = extensionOf(path);
  if (ext != ".png" && ext != ".exr") throw IoError(path, "detail maps are written as .png or .exr, not '" + ext + "'");
  const int n = maps.size;
  const size_t texels = static_cast<size_t>(n) * static_cast<size_t>(n);
  if (n <= 0 || maps.displacement.size() != texels || maps.normal.size() != 3 * texels)
    throw IoError(path, "the detail maps are empty or inconsistent");
  double scale = 1.0;
  std::string bytes;
  if (kind == DetailMapKind::Displacement) {
    if (ext == ".png") {
      scale = maps.peak > 0.0 ? maps.peak : 1.0;
      std::vector<std::uint16_t> grey(texels);
      for (size_t i = 0; i < texels; ++i)
        grey[i] =
            static_cast<std::uint16_t>(std::clamp(std::lround(32768.0 + 32767.0 * maps.displacement[i] / scale), 0L, 65535L));
      bytes = encodePng(path, n, PNG_FORMAT_LINEAR_Y, grey.data());
    } else {
      bytes = encodeExr(path, n, maps.displacement, 1);
    }
  } else {
    std::vector<float> encoded(3 * texels);
    for (size_t i = 0; i < encoded.size(); ++i) encoded[i] = std::clamp(maps.normal[i] * 0.5f + 0.5f, 0.0f, 1.0f);
    if (ext == ".png") {
      std::vector<std::uint8_t> rgb(encoded.size());
      for (size_t i = 0; i < encoded.size(); ++i) rgb[i] = static_cast<std::uint8_t>(std::lround(encoded[i] * 255.0f));
      bytes = encodePng(path, n, PNG_FORMAT_RGB, rgb.data());
    } else {
      bytes = encodeExr(path, n, encoded, 3);
    }
  }
  writeFileAtomic(path, bytes);
  return scale;
}

}  // namespace mien
