list(APPEND SHADELAB_GALLERY_SOURCES
  src/shadelab/gallery/bitmap_font.cpp
  src/shadelab/gallery/canvas.cpp
  src/shadelab/gallery/figure.cpp
  src/shadelab/gallery/gallery_meshes.cpp
  src/shadelab/gallery/gallery_writer.cpp
  src/shadelab/gallery/overlay.cpp
  src/shadelab/gallery/plot.cpp
  src/shadelab/gallery/projection.cpp
  src/shadelab/gallery/special_panels.cpp
)
