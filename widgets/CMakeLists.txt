# human_widgets: VTK scene pieces (surface, skeleton, the four-view layout, PNG output).
# VTK appears only here and in the tools that need it; libhuman stays VTK-free.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonMath
  CommonTransforms
  IOImage
  ImagingCore
  InteractionStyle
  RenderingAnnotation
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
)

add_library(human_widgets
  src/png_output.cpp
  src/polydata.cpp
  src/render.cpp
  src/side_by_side.cpp
  src/skeleton.cpp
  src/surface.cpp
  src/version.cpp
  src/view.cpp
  src/view_layout.cpp
)
target_include_directories(human_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(human_widgets PUBLIC human_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS human_widgets MODULES ${VTK_LIBRARIES})
