# Sequence formats (PTB, TUM RGB-D, VOT), datasets and results files, frame
# loading and the frame cache; the guarded JSON parsing of users' files.
add_library(rgbd_tracking_io
  dataset.cc
  depth_codec.cc
  exif_orientation.cc
  frame_cache.cc
  frame_loader.cc
  jpeg_decoder.cc
  json_file.cc
  png_decoder.cc
  poses.cc
  ptb_format.cc
  sequence.cc
  sequence_info.cc
  tum_format.cc
  vot_format.cc
)
rgbd_precompile_headers(rgbd_tracking_io)
target_link_libraries(rgbd_tracking_io
  PUBLIC
    rgbd_tracking_core
    # json_file.h exposes nlohmann's types
    nlohmann_json::nlohmann_json
  PRIVATE
    opencv_imgcodecs
    PNG::PNG
    JPEG::JPEG
    Threads::Threads
)
