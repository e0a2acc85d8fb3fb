# The contract both backends meet: camera, Frame (the AOV planes), image I/O, shading,
# sample streams.
add_library(ocular_render STATIC
  camera.cpp
  framing.cpp
  frame.cpp
  frame_memory.cpp
  image_io.cpp
)
target_link_libraries(ocular_render PUBLIC ocular_scene PRIVATE PkgConfig::OIIO)
