#include "tracking/io/jpeg_decoder.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
#include <jerror.h>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/io/exif_orientation.h"

namespace rgbd::tracking {
namespace {

constexpr int kApp1 = JPEG_APP0 + 1;

// What libjpeg's callbacks see; plain data only, as errors leave through
// longjmp.
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void OnError(j_common_ptr info) {
  auto* errors = reinterpret_cast<ErrorManager*>(info->err);
  if (errors->message[0] == '\0') (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// Warnings that leave the decoded pixels right. Not "extraneous bytes
// before marker": after scan data it means the entropy decoder stopped
// before the data did, which damaged data does (a flipped byte in a scan).
bool Harmless(int code) {
  return code == JWRN_JFIF_MAJOR || code == JWRN_ADOBE_XFORM || code == JWRN_BOGUS_ICC ||
         code == JWRN_NOT_SEQUENTIAL;
}

// level < 0: a warning, which is damaged data unless Harmless; level > 0:
// trace messages, never printed.
void OnMessage(j_common_ptr info, int level) {
  if (level < 0 && !Harmless(info->err->msg_code)) OnError(info);
}

void OnProgress(j_common_ptr info) {
  if (!info->is_decompressor) return;
  auto* decompress = reinterpret_cast<j_decompress_ptr>(info);
  if (decompress->input_scan_number > kMaxJpegScans) {
    auto* errors = reinterpret_cast<ErrorManager*>(info->err);
    std::snprintf(errors->message, sizeof errors->message,
                  "more than %d scans in a progressive JPEG; refused", kMaxJpegScans);
    std::longjmp(errors->jump, 1);
  }
}

// The stages that may longjmp back hold no object with a destructor; the
// image is made between them.
bool ReadHeader(j_decompress_ptr info, ErrorManager* errors) {
  if (setjmp(errors->jump)) return false;
  jpeg_read_header(info, TRUE);
  return true;
}

bool ReadPixels(j_decompress_ptr info,
                ErrorManager* errors,
                J_COLOR_SPACE space,
                int components,
                unsigned char* pixels,
                std::size_t step,
                JDIMENSION rows) {
  if (setjmp(errors->jump)) return false;
  info->out_color_space = space;
  info->out_color_components = components;
  jpeg_start_decompress(info);
  if (info->output_height != rows ||
      info->output_width * static_cast<std::size_t>(info->output_components) > step) {
    std::snprintf(errors->message, sizeof errors->message, "unexpected output size");
    std::longjmp(errors->jump, 1);
  }
  while (info->output_scanline < info->output_height) {
    JSAMPROW row = pixels + step * info->output_scanline;
    if (jpeg_read_scanlines(info, &row, 1) != 1) {
      std::snprintf(errors->message, sizeof errors->message, "the decoder stopped early");
      std::longjmp(errors->jump, 1);
    }
  }
  jpeg_finish_decompress(info);
  return true;
}

class Decompressor {
 public:
  Decompressor() {
    info_.err = jpeg_std_error(&errors_.pub);
    errors_.pub.error_exit = OnError;
    errors_.pub.emit_message = OnMessage;
    errors_.message[0] = '\0';
    progress_.progress_monitor = OnProgress;
    jpeg_create_decompress(&info_);  // only fails for a library version mismatch
    info_.progress = &progress_;
  }
  ~Decompressor() { jpeg_destroy_decompress(&info_); }
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;

  j_decompress_ptr info() { return &info_; }
  ErrorManager* errors() { return &errors_; }

 private:
  jpeg_decompress_struct info_{};
  ErrorManager errors_{};
  jpeg_progress_mgr progress_{};
};

// The orientation of the first APP1 marker holding Exif.
int Orientation(j_decompress_ptr info) {
  for (jpeg_saved_marker_ptr m = info->marker_list; m != nullptr; m = m->next) {
    if (m->marker != kApp1) continue;
    // "Exif\0\0" then the TIFF header.
    if (m->data_length > 6) return ExifOrientation(m->data + 6, m->data_length - 6);
    return 1;
  }
  return 1;
}

[[noreturn]] void Fail(const std::string& file, const ErrorManager& errors) {
  throw DataError(file, std::string("cannot decode JPEG: ") +
                            (errors.message[0] ? errors.message : "libjpeg failed"));
}

}  // namespace

cv::Mat DecodeJpeg(const unsigned char* data,
                   std::size_t size,
                   int flags,
                   const std::string& file,
                   int64_t max_pixels) {
  if (flags != cv::IMREAD_COLOR && flags != cv::IMREAD_UNCHANGED) {
    throw std::invalid_argument("DecodeJpeg: flags must be IMREAD_COLOR or IMREAD_UNCHANGED");
  }
  if (size == 0) throw DataError(file, "cannot decode JPEG: empty file");
  Decompressor decompressor;
  j_decompress_ptr info = decompressor.info();
  jpeg_mem_src(info, data, static_cast<unsigned long>(size));
  if (flags == cv::IMREAD_COLOR) jpeg_save_markers(info, kApp1, 0xFFFF);
  if (!ReadHeader(info, decompressor.errors())) Fail(file, *decompressor.errors());
  if (int64_t{info->image_width} * info->image_height > max_pixels) {
    throw DataError(file, "JPEG declares " + std::to_string(info->image_width) + "x" +
                              std::to_string(info->image_height) + ", more than the " +
                              std::to_string(max_pixels) + " pixels read; refused");
  }
  if (info->num_components == 4) {
    // CMYK or YCCK: OpenCV converts with its own formula; let it.
    const cv::Mat image = cv::imdecode(
        cv::Mat(1, static_cast<int>(size), CV_8U, const_cast<unsigned char*>(data)), flags);
    if (image.empty()) throw DataError(file, "cannot decode JPEG");
    return image;
  }
  const bool color = flags == cv::IMREAD_COLOR || info->num_components > 1;
  const int orientation = flags == cv::IMREAD_COLOR ? Orientation(info) : 1;
  cv::Mat image(static_cast<int>(info->image_height), static_cast<int>(info->image_width),
                color ? CV_8UC3 : CV_8UC1);
  if (!ReadPixels(info, decompressor.errors(), color ? JCS_EXT_BGR : JCS_GRAYSCALE,
                  color ? 3 : 1, image.data, image.step, info->image_height)) {
    Fail(file, *decompressor.errors());
  }
  ApplyExifOrientation(image, orientation);
  return image;
}

}  // namespace rgbd::tracking
