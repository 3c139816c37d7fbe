# One build for both targets: the browser (Emscripten -> WebGL2) and the desktop (GLFW + OpenGL ES 3.0).
# Presets in CMakePresets.json pick the toolchain; everything below is shared.
cmake_minimum_required(VERSION 3.20)
project(grass LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRASS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASS_TESTS "Build the native unit tests" ON)
set(GRASS_OUTPUT_DIR "${CMAKE_SOURCE_DIR}/build/native" CACHE PATH "Where the program and its page go")

# --- third-party: found on the system or unpacked by scripts/bootstrap.sh, never committed ----------
set(IMGUI_DIR "${CMAKE_SOURCE_DIR}/build/deps/imgui" CACHE PATH "Dear ImGui sources (Debian source package)")
if(NOT EXISTS "${IMGUI_DIR}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui not found in ${IMGUI_DIR}: run scripts/bootstrap.sh (it unpacks Debian's imgui source package)")
endif()
if(NOT EXISTS "/usr/include/glm/glm.hpp")
  message(FATAL_ERROR "GLM not found (/usr/include/glm): install Debian package libglm-dev (scripts/bootstrap.sh does)")
endif()
if(NOT EXISTS "/usr/include/stb/stb_image_write.h")
  message(FATAL_ERROR "stb not found (/usr/include/stb): install Debian package libstb-dev (scripts/bootstrap.sh does)")
endif()

# Under Emscripten, -I/usr/include would pull glibc headers in; point at folders holding only glm / stb.
set(THIRD_PARTY_INC "${CMAKE_BINARY_DIR}/third_party_include")
file(MAKE_DIRECTORY "${THIRD_PARTY_INC}")
if(NOT EXISTS "${THIRD_PARTY_INC}/glm")
  file(CREATE_LINK "/usr/include/glm" "${THIRD_PARTY_INC}/glm" SYMBOLIC)
endif()
if(NOT EXISTS "${THIRD_PARTY_INC}/stb")
  file(CREATE_LINK "/usr/include/stb" "${THIRD_PARTY_INC}/stb" SYMBOLIC)
endif()

# Sanitizer build (preset native-asan): every target below (grass, grass_scene, imgui, unit_tests) is
# compiled and linked with the same flags. float-cast-overflow is UB in C++ but not part of GCC's
# -fsanitize=undefined, so it is named on its own; no-recover makes every UB report fatal.
if(GRASS_SANITIZE)
  if(EMSCRIPTEN)
    message(FATAL_ERROR "GRASS_SANITIZE is for the native build only")
  endif()
  set(GRASS_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow
      -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
  add_compile_options(${GRASS_SANITIZE_FLAGS})
  add_link_options(${GRASS_SANITIZE_FLAGS})
endif()

# --- shaders: files under shaders/, embedded into the binary (no runtime file loading on the web) ----
file(GLOB SHADER_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/shaders/*.glsl"
     "${CMAKE_SOURCE_DIR}/shaders/*.vert" "${CMAKE_SOURCE_DIR}/shaders/*.frag")
set(EMBEDDED_SHADERS "${CMAKE_BINARY_DIR}/generated/EmbeddedShaders.cpp")
string(REPLACE ";" "|" SHADER_FILES_ARG "${SHADER_FILES}")
add_custom_command(
  OUTPUT "${EMBEDDED_SHADERS}"
  COMMAND ${CMAKE_COMMAND} "-DOUT=${EMBEDDED_SHADERS}" "-DFILES=${SHADER_FILES_ARG}" -P "${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake"
  DEPENDS ${SHADER_FILES} "${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake"
  COMMENT "Embedding shaders"
  VERBATIM)

# --- pure code (no GL): scene data and maths, settings; unit-tested natively ------------------------
add_library(grass_scene STATIC
  src/scene/Settings.cpp
  src/scene/Quality.cpp
  src/scene/AutoScale.cpp
  src/scene/Terrain.cpp
  src/scene/GrassField.cpp
  src/scene/Camera.cpp
  src/scene/Controls.cpp
  src/scene/Materials.cpp
  src/scene/Culling.cpp
  src/scene/GrassLod.cpp
  src/scene/Cascades.cpp
  src/scene/Clipmap.cpp
  src/scene/Meadow.cpp
  src/scene/BladePool.cpp
  src/scene/ScreenDensity.cpp
  src/scene/Clumps.cpp
  src/scene/Sky.cpp
  src/scene/WeatherNoise.cpp
  src/gfx/VertexFormat.cpp
  src/gfx/MipChain.cpp
  src/app/CommandLine.cpp)
target_include_directories(grass_scene PUBLIC src)
target_include_directories(grass_scene SYSTEM PUBLIC "${THIRD_PARTY_INC}")
target_compile_definitions(grass_scene PUBLIC GLM_FORCE_CXX17 GLM_FORCE_SILENT_WARNINGS)
target_compile_options(grass_scene PRIVATE -Wall -Wextra)

# --- Dear ImGui with its GLFW and OpenGL3 (ES 3 / WebGL2) backends ----------------------------------
add_library(imgui STATIC
  ${IMGUI_DIR}/imgui.cpp ${IMGUI_DIR}/imgui_draw.cpp ${IMGUI_DIR}/imgui_tables.cpp
  ${IMGUI_DIR}/imgui_widgets.cpp
  ${IMGUI_DIR}/backends/imgui_impl_glfw.cpp ${IMGUI_DIR}/backends/imgui_impl_opengl3.cpp)
target_include_directories(imgui SYSTEM PUBLIC ${IMGUI_DIR} ${IMGUI_DIR}/backends)
target_compile_definitions(imgui PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_DISABLE_OBSOLETE_FUNCTIONS)

# --- the program ------------------------------------------------------------------------------------
set(APP_SOURCES
  src/main.cpp
  src/app/App.cpp
  src/app/Automation.cpp
  src/gfx/Gl.cpp
  src/gfx/Buffer.cpp
  src/gfx/VertexArray.cpp
  src/gfx/Mesh.cpp
  src/gfx/Texture.cpp
  src/gfx/Framebuffer.cpp
  src/gfx/Program.cpp
  src/gfx/GpuTimer.cpp
  src/render/Renderer.cpp
  src/render/GBuffer.cpp
  src/render/TerrainMesh.cpp
  src/render/ClipmapTerrain.cpp
  src/render/GrassRenderer.cpp
  src/render/BladeCache.cpp
  src/render/ShadowPass.cpp
  src/render/TrailPass.cpp
  src/render/GBufferPass.cpp
  src/render/AtmospherePass.cpp
  src/render/LightingPass.cpp
  src/render/PostPass.cpp
  src/render/UiCache.cpp
  src/render/UiPass.cpp
  src/ui/SettingsPanel.cpp
  "${EMBEDDED_SHADERS}")

if(EMSCRIPTEN)
  list(APPEND APP_SOURCES src/platform/PlatformWeb.cpp)
else()
  list(APPEND APP_SOURCES src/platform/PlatformNative.cpp src/platform/ImageWriter.cpp)
endif()

add_executable(grass ${APP_SOURCES})
target_link_libraries(grass PRIVATE grass_scene imgui)
target_compile_options(grass PRIVATE -Wall -Wextra)
set_target_properties(grass PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${GRASS_OUTPUT_DIR}")

if(EMSCRIPTEN)
  include(emscripten/web.cmake)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
  find_library(GLESv2_LIB GLESv2)
  if(NOT GLESv2_LIB)
    message(FATAL_ERROR "libGLESv2 not found: install Debian package libgles-dev (scripts/bootstrap.sh does)")
  endif()
  target_link_libraries(imgui PUBLIC PkgConfig::GLFW3 ${GLESv2_LIB})
  target_link_libraries(grass PRIVATE PkgConfig::GLFW3 ${GLESv2_LIB})
  target_compile_definitions(grass PRIVATE GRASS_DEBUG_GL=$<CONFIG:Debug>)

  if(GRASS_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(unit_tests
      tests/unit/SettingsTest.cpp
      tests/unit/SkyTest.cpp
      tests/unit/TerrainTest.cpp
      tests/unit/GrassFieldTest.cpp
      tests/unit/VertexFormatTest.cpp
      tests/unit/CameraTest.cpp
      tests/unit/ControlsTest.cpp
      tests/unit/MaterialsTest.cpp
      tests/unit/MipChainTest.cpp
      tests/unit/LodCullingTest.cpp
      tests/unit/JitterTest.cpp

      tests/unit/CascadesTest.cpp
      tests/unit/ClipmapTest.cpp
      tests/unit/ClumpsTest.cpp
      tests/unit/ScreenDensityTest.cpp
      tests/unit/TrailTest.cpp
      tests/unit/QualityTest.cpp
      tests/unit/AutoScaleTest.cpp
      tests/unit/BladePoolTest.cpp)
    target_link_libraries(unit_tests PRIVATE grass_scene GTest::gtest GTest::gtest_main)
    include(GoogleTest)
    gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 30)
  endif()
endif()
