# One test binary per source file of tracking/io/.
foreach(name
    dataset
    depth_codec
    frame_cache
    frame_loader
    jpeg_decoder
    json_file
    png_decoder
    poses
    ptb_format
    sequence
    sequence_info
    tum_format
    vot_format
  )
  rgbd_test(NAME tracking_io_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_io opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
# The decoders' tests write files of every kind with libpng and libjpeg.
target_link_libraries(tracking_io_png_decoder_test PRIVATE PNG::PNG)
target_link_libraries(tracking_io_jpeg_decoder_test PRIVATE JPEG::JPEG opencv_imgproc)
