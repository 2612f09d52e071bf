# Off-screen rendering (OSMesa, libosmesa6-dev) of the car with MuJoCo's
# renderer, and video/PNG files through FFmpeg's libraries.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_library(elevsim_render STATIC
  car_renderer.cc
  record_view.cc
  record_video.cc
  trip_view.cc
  video_writer.cc
)
target_include_directories(elevsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_render PUBLIC elevsim_plugin PkgConfig::OSMESA PkgConfig::FFMPEG)
