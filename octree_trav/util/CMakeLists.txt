# What every part shares and that knows nothing of maps: Status (errors as values), assertions,
# atomic file writing and JSON string quoting. The core links it, and through the core every other part.
octotrav_library(octotrav_util SHARED SOURCES src/AtomicFile.cpp src/JsonText.cpp)
target_include_directories(octotrav_util PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS octotrav_util LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
