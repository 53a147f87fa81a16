# Pictures: an RGBA image, PNG through libpng (written atomically), text and colour scales
# drawn by cairo, and the 2D-projection picture. No PCL, no DDS.
octotrav_library(octotrav_image SHARED SOURCES
  src/RgbaImage.cpp
  src/PngWriter.cpp
  src/PngReader.cpp
  src/Canvas.cpp
  src/GridPicture.cpp
)
target_include_directories(octotrav_image PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(octotrav_image
  PUBLIC octotrav::octotrav_core octotrav::octotrav_util
  PRIVATE octotrav_dep::png octotrav_dep::cairo)
install(TARGETS octotrav_image LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
