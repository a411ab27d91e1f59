// Detail maps as files: 16-bit PNG displacement with its scale, 8-bit RGB PNG normals, float EXR of
// both, read back with libpng and OpenEXR; a wrong extension or folder is refused with nothing written.
#include "core/io/image_io.h"

#include "core/base/errors.h"
#include "tests/support/temp_dir.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>

namespace mien {

namespace {
// A 32² map: displacement a ramp from −0.5 to +1 (peak 1) along x, normals tilted along y.
DetailMaps ramp() {
  DetailMaps m;
  m.size = 32;
  m.displacement.resize(32 * 32);
  m.normal.resize(32 * 32 * 3);
  m.covered.assign(32 * 32, 1);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const size_t i = static_cast<size_t>(y * 32 + x);
      m.displacement[i] = static_cast<float>(-0.5 + 1.5 * x / 31.0);
      const double a = (y - 16) / 40.0;
      m.normal[3 * i] = 0.0f;
      m.normal[3 * i + 1] = static_cast<float>(std::sin(a));
      m.normal[3 * i + 2] = static_cast<float>(std::cos(a));
    }
  m.peak = 1.0;
  return m;
}

std::vector<std::uint16_t> readPng16(const std::string& path, int& size) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << image.message;
  image.format = PNG_FORMAT_LINEAR_Y;
  size = static_cast<int>(image.width);
  std::vector<std::uint16_t> px(PNG_IMAGE_SIZE(image) / 2);
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) << image.message;
  return px;
}

std::vector<std::uint8_t> readPngRgb(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << image.message;
  EXPECT_EQ(image.format & PNG_FORMAT_FLAG_COLOR, static_cast<png_uint_32>(PNG_FORMAT_FLAG_COLOR));  // stored as RGB
  image.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> px(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) << image.message;
  return px;
}

std::vector<float> readExr(const std::string& path, const std::vector<std::string>& channels) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
  EXPECT_EQ(w, 32);
  EXPECT_EQ(h, 32);
  std::vector<float> px(static_cast<size_t>(w * h) * channels.size());
  Imf::FrameBuffer frame;
  const size_t xs = sizeof(float) * channels.size(), ys = xs * static_cast<size_t>(w);
  for (size_t c = 0; c < channels.size(); ++c) {
    EXPECT_NE(file.header().channels().findChannel(channels[c]), nullptr) << channels[c];
    frame.insert(channels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(px.data() + c), xs, ys));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  return px;
}
}  // namespace

TEST(ImageIo, PngAndExrDetailMapsReadBack) {
  const DetailMaps m = ramp();
  test::TempDir dir;
  EXPECT_DOUBLE_EQ(writeDetailMap(dir.file("d.png"), m, DetailMapKind::Displacement), 1.0);
  int size = 0;
  const std::vector<std::uint16_t> grey = readPng16(dir.file("d.png"), size);
  ASSERT_EQ(size, 32);
  for (size_t i = 0; i < grey.size(); ++i) EXPECT_NEAR((grey[i] - 32768.0) / 32767.0, m.displacement[i], 1.0 / 32767.0) << i;
  writeDetailMap(dir.file("n.png"), m, DetailMapKind::Normal);
  const std::vector<std::uint8_t> rgb = readPngRgb(dir.file("n.png"));
  ASSERT_EQ(rgb.size(), m.normal.size());
  for (size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(rgb[i] / 255.0 * 2.0 - 1.0, m.normal[i], 1.0 / 255.0 + 1e-6) << i;
  writeDetailMap(dir.file("d.exr"), m, DetailMapKind::Displacement);
  const std::vector<float> y = readExr(dir.file("d.exr"), {"Y"});
  for (size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], m.displacement[i]) << i;  // floats, exactly
  writeDetailMap(dir.file("n.exr"), m, DetailMapKind::Normal);
  const std::vector<float> n = readExr(dir.file("n.exr"), {"R", "G", "B"});
  for (size_t i = 0; i < n.size(); ++i) EXPECT_NEAR(n[i], m.normal[i] * 0.5f + 0.5f, 1e-7) << i;
  // A PNG displacement's scale is the peak: a smaller pattern uses the whole 16-bit range too.
  DetailMaps small = m;
  for (float& v : small.displacement) v *= 0.01f;
  small.peak = 0.01;
  EXPECT_DOUBLE_EQ(writeDetailMap(dir.file("s.png"), small, DetailMapKind::Displacement), 0.01);
  EXPECT_EQ(readPng16(dir.file("s.png"), size).back(), 65535);
}

TEST(ImageIo, AWrongExtensionFolderOrMapIsRefusedAndWritesNothing) {
  const DetailMaps m = ramp();
  test::TempDir dir;
  EXPECT_THROW(writeDetailMap(dir.file("d.jpg"), m, DetailMapKind::Displacement), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("d.jpg")));
  EXPECT_THROW(writeDetailMap(dir.file("missing/d.png"), m, DetailMapKind::Normal), IoError);
  DetailMaps broken = m;
  broken.normal.pop_back();
  EXPECT_THROW(writeDetailMap(dir.file("b.png"), broken, DetailMapKind::Normal), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.png")));
  // An existing file stays as it was when a write is refused.
  writeDetailMap(dir.file("keep.exr"), m, DetailMapKind::Displacement);
  const auto before = std::filesystem::file_size(dir.file("keep.exr"));
  EXPECT_THROW(writeDetailMap(dir.file("keep.exr"), broken, DetailMapKind::Displacement), IoError);
  EXPECT_EQ(std::filesystem::file_size(dir.file("keep.exr")), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

}  // namespace mien
