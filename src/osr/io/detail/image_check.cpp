#include "osr/io/detail/image_check.hpp"

#include <csetjmp>
#include <cstddef>
#include <cstdio>  // before jpeglib.h, which needs size_t and FILE
#include <cstring>
#include <vector>

// clang-format off
#include <jpeglib.h>
#include <png.h>
// clang-format on

#include "osr/io/config_error.hpp"

namespace osr::io::detail {

namespace {

// libjpeg reports through these: every error and every warning jumps back to check_jpeg with
// the decoder's message (trace messages, level > 0, are dropped).
struct JpegErrors {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpeg_fail(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

void jpeg_message(j_common_ptr c, int level) {
  if (level < 0) jpeg_fail(c);  // a warning: corrupt or truncated data
}

// Decodes the whole image (grey, the fastest settings); false with the decoder's message in
// `errors.message` on an error or warning. Plain C inside: no C++ object lives across the setjmp.
bool decode_jpeg(const unsigned char* data, unsigned long size, JpegErrors& errors,
                 jpeg_decompress_struct& cinfo) {
  cinfo.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = jpeg_fail;
  errors.mgr.emit_message = jpeg_message;
  errors.message[0] = '\0';
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, size);
  jpeg_read_header(&cinfo, TRUE);
  if (static_cast<unsigned long long>(cinfo.image_width) * cinfo.image_height > kMaxImagePixels) {
    std::snprintf(errors.message, sizeof errors.message, "%u×%u pixels, more than 2^28",
                  cinfo.image_width, cinfo.image_height);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  cinfo.out_color_space = JCS_GRAYSCALE;
  cinfo.dct_method = JDCT_IFAST;
  cinfo.do_fancy_upsampling = FALSE;
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE,
                                              cinfo.output_width * cinfo.output_components, 1);
  while (cinfo.output_scanline < cinfo.output_height) jpeg_read_scanlines(&cinfo, row, 1);
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

}  // namespace

bool looks_like_jpeg(const std::string& bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
         static_cast<unsigned char>(bytes[1]) == 0xD8 &&
         static_cast<unsigned char>(bytes[2]) == 0xFF;
}

bool looks_like_png(const std::string& bytes) {
  return bytes.size() >= 8 &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

void check_jpeg(const std::string& bytes, const std::string& path) {
  JpegErrors errors{};
  jpeg_decompress_struct cinfo{};
  if (!decode_jpeg(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), errors,
                   cinfo))
    throw InputError(path, "", std::string("not a readable JPEG image (") + errors.message + ")");
}

void check_png(const std::string& bytes, const std::string& path) {
  // libpng's simplified API keeps its messages in `image.message` and prints nothing.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  const auto fail = [&](const char* what) {
    const std::string message = what;
    png_image_free(&image);
    throw InputError(path, "", "not a readable PNG image (" + message + ")");
  };
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) fail(image.message);
  if (static_cast<unsigned long long>(image.width) * image.height > kMaxImagePixels)
    fail("more than 2^28 pixels");
  image.format = PNG_FORMAT_GRAY;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) fail(image.message);
  if (image.warning_or_error & PNG_IMAGE_WARNING) fail(image.message);
  png_image_free(&image);
}

}  // namespace osr::io::detail
