# pronk_render: GL loader, scene renderer, OSMesa context, ImGui overlay, video and PNG
# output. Links pronk_core (model and state types); never includes app/.
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

# The GL 3.3 core loader, generated at build time by Debian's python3-glad.
# --reproducible uses the specs shipped with the package instead of downloading them.
# The packaged script is called by its path: the python3 first in PATH may lack the module.
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GLAD_EXECUTABLE)
  find_program(GLAD_EXECUTABLE glad REQUIRED)
endif()
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h ${GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --out-path ${GLAD_DIR} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)

set(IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends)

add_library(pronk_render STATIC
  ${GLAD_DIR}/src/gl.c
  ${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp
  gl_loader.cpp
  offscreen_context.cpp
  atomic_file.cpp
  image.cpp
  contact_sheet.cpp
  video_writer.cpp
  yuv_frame.cpp
  video_reader.cpp
  camera.cpp
  meshes.cpp
  gl_program.cpp
  scene_batch.cpp
  scene_renderer.cpp
  scene_from_state.cpp
  gait_diagram.cpp
  overlay_renderer.cpp
)
# The ImGui backend includes no GL header of its own with the custom loader: give it glad's.
set_source_files_properties(${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h;-w")
# glad's headers are public so that the GUI's own GL calls use the same loader; no public
# header of pronk_render includes them.
target_include_directories(pronk_render
  PUBLIC ${PROJECT_SOURCE_DIR} ${GLAD_DIR}/include /usr/include/imgui/backends)
target_link_libraries(pronk_render
  PUBLIC pronk_core pronk_gait PkgConfig::IMGUI
  PRIVATE PkgConfig::OSMESA PkgConfig::STB PkgConfig::FFMPEG Threads::Threads ${CMAKE_DL_LIBS})
