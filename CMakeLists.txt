# One build for both targets: the browser (Emscripten -> WebGL2) and the desktop (GLFW + OpenGL ES 3.0).
# Presets in CMakePresets.json pick the toolchain; everything below is shared.
cmake_minimum_required(VERSION 3.20)
project(grass VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# This file builds the library (grass::grass) and, when it is the top project, the program that
# walks through the meadow and the unit tests. Another project can add_subdirectory() it for the
# library alone, or install it and find_package(grass CONFIG) (docs/EMBEDDING.md).
set(GRASS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(GRASS_TOP_LEVEL ON)
else()
  set(GRASS_TOP_LEVEL OFF)
endif()
option(GRASS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASS_APP "Build the program (the walker, its settings panel, its window)" ${GRASS_TOP_LEVEL})
option(GRASS_TESTS "Build the native unit tests" ${GRASS_TOP_LEVEL})
option(GRASS_INSTALL "Install rules for the grass package" ON)
set(GRASS_OUTPUT_DIR "${GRASS_ROOT}/build/native" CACHE PATH "Where the program and its page go")

# --- third-party: found on the system or unpacked by scripts/bootstrap.sh, never committed ----------
set(IMGUI_DIR "${GRASS_ROOT}/build/deps/imgui" CACHE PATH "Dear ImGui sources (Debian source package)")
if(GRASS_APP AND NOT EXISTS "${IMGUI_DIR}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui not found in ${IMGUI_DIR}: run scripts/bootstrap.sh (it unpacks Debian's imgui source package)")
endif()
if(NOT EXISTS "/usr/include/glm/glm.hpp")
  message(FATAL_ERROR "GLM not found (/usr/include/glm): install Debian package libglm-dev (scripts/bootstrap.sh does)")
endif()
if(NOT EXISTS "/usr/include/stb/stb_image.h" OR (GRASS_APP AND NOT EXISTS "/usr/include/stb/stb_image_write.h"))
  message(FATAL_ERROR "stb not found (/usr/include/stb): install Debian package libstb-dev (scripts/bootstrap.sh does)")
endif()

# Under Emscripten, -I/usr/include would pull glibc headers in; point at folders holding only glm / stb.
set(THIRD_PARTY_INC "${CMAKE_CURRENT_BINARY_DIR}/third_party_include")
file(MAKE_DIRECTORY "${THIRD_PARTY_INC}")
if(NOT EXISTS "${THIRD_PARTY_INC}/glm")
  file(CREATE_LINK "/usr/include/glm" "${THIRD_PARTY_INC}/glm" SYMBOLIC)
endif()
if(NOT EXISTS "${THIRD_PARTY_INC}/stb")
  file(CREATE_LINK "/usr/include/stb" "${THIRD_PARTY_INC}/stb" SYMBOLIC)
endif()

# Sanitizer build (preset native-asan): every target below (grass_library, grass_app_core, grass, imgui, unit_tests) is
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
file(GLOB SHADER_FILES CONFIGURE_DEPENDS "${GRASS_ROOT}/shaders/*.glsl"
     "${GRASS_ROOT}/shaders/*.vert" "${GRASS_ROOT}/shaders/*.frag")
set(EMBEDDED_SHADERS "${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedShaders.cpp")
string(REPLACE ";" "|" SHADER_FILES_ARG "${SHADER_FILES}")
add_custom_command(
  OUTPUT "${EMBEDDED_SHADERS}"
  COMMAND ${CMAKE_COMMAND} "-DOUT=${EMBEDDED_SHADERS}" "-DFILES=${SHADER_FILES_ARG}" -P "${GRASS_ROOT}/cmake/EmbedShaders.cmake"
  DEPENDS ${SHADER_FILES} "${GRASS_ROOT}/cmake/EmbedShaders.cmake"
  COMMENT "Embedding shaders"
  VERBATIM)

# --- the library: grass::grass (include/grass/ is its whole public face) ------------------------------
# Pure code (scene: data and maths, no GL), the GL layer (gfx), the passes (render) and the door
# (engine/Meadow.cpp), with the shaders compiled in. No ImGui, no GLFW: the window, the loop and the
# panel belong to the program that links it.
add_library(grass_library STATIC
  src/scene/Settings.cpp
  src/scene/Quality.cpp
  src/scene/AutoScale.cpp
  src/scene/Terrain.cpp
  src/scene/Heightmap.cpp
  src/scene/Land.cpp
  src/scene/GrowthField.cpp
  src/scene/Water.cpp
  src/scene/GrassField.cpp
  src/scene/Camera.cpp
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
  src/scene/Weather.cpp
  src/gfx/VertexFormat.cpp
  src/gfx/MipChain.cpp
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
  src/render/GrowthTexture.cpp
  src/render/GrassRenderer.cpp
  src/render/BladeCache.cpp
  src/render/ShadowPass.cpp
  src/render/TrailPass.cpp
  src/render/RainPass.cpp
  src/render/GBufferPass.cpp
  src/render/WaterPass.cpp
  src/render/DepthProbe.cpp
  src/render/AtmospherePass.cpp
  src/render/LightingPass.cpp
  src/render/PostPass.cpp
  src/render/PreviewPass.cpp
  src/render/Meshes.cpp
  src/engine/Meadow.cpp
  "${EMBEDDED_SHADERS}")
add_library(grass::grass ALIAS grass_library)
include(GNUInstallDirs)
set_target_properties(grass_library PROPERTIES OUTPUT_NAME grass EXPORT_NAME grass)
target_compile_features(grass_library PUBLIC cxx_std_17)
target_include_directories(grass_library PUBLIC "$<BUILD_INTERFACE:${GRASS_ROOT}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_include_directories(grass_library PRIVATE "${GRASS_ROOT}/src")
target_include_directories(grass_library SYSTEM PRIVATE "${THIRD_PARTY_INC}")
target_compile_definitions(grass_library PRIVATE GLM_FORCE_CXX17 GLM_FORCE_SILENT_WARNINGS)
target_compile_options(grass_library PRIVATE -Wall -Wextra)
if(EMSCRIPTEN)
  # The library draws with WebGL 2: a program that links it asks Emscripten for it.
  target_link_options(grass_library INTERFACE -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
else()
  find_library(GLESv2_LIB GLESv2)
  if(NOT GLESv2_LIB)
    message(FATAL_ERROR "libGLESv2 not found: install Debian package libgles-dev (scripts/bootstrap.sh does)")
  endif()
  # By name in the installed package, so that a moved prefix still links (the linker finds it).
  target_link_libraries(grass_library PUBLIC "$<BUILD_INTERFACE:${GLESv2_LIB}>" "$<INSTALL_INTERFACE:GLESv2>")
  target_compile_definitions(grass_library PRIVATE GRASS_DEBUG_GL=$<CONFIG:Debug>)
endif()

# The package: `cmake --install <build dir> --prefix DIR`, then find_package(grass CONFIG) and
# grass::grass (docs/EMBEDDING.md). Every path in it is relative to the prefix.
if(GRASS_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS grass_library EXPORT grassTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY "${GRASS_ROOT}/include/grass" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT grassTargets NAMESPACE grass:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grass)
  configure_package_config_file("${GRASS_ROOT}/cmake/grassConfig.cmake.in" "${CMAKE_CURRENT_BINARY_DIR}/grassConfig.cmake"
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grass)
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/grassConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/grassConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/grassConfigVersion.cmake"
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grass)
endif()

if(NOT GRASS_APP)
  return()
endif()

# --- the program: the walker, the panel, the platforms; a user of grass::grass ---------------------
# The pure part of the program (its camera, its input mapping, the paint tool's ground picking, its
# command line), unit-tested.
add_library(grass_app_core STATIC
  src/app/CommandLine.cpp
  src/app/Controls.cpp
  src/app/GroundPick.cpp
  src/app/Walker.cpp)
target_include_directories(grass_app_core PUBLIC "${GRASS_ROOT}/src")
target_include_directories(grass_app_core SYSTEM PUBLIC "${THIRD_PARTY_INC}")
target_compile_definitions(grass_app_core PUBLIC GLM_FORCE_CXX17 GLM_FORCE_SILENT_WARNINGS)
target_compile_options(grass_app_core PRIVATE -Wall -Wextra)
target_link_libraries(grass_app_core PUBLIC grass::grass)

# Dear ImGui with its GLFW and OpenGL3 (ES 3 / WebGL2) backends.
add_library(imgui STATIC
  ${IMGUI_DIR}/imgui.cpp ${IMGUI_DIR}/imgui_draw.cpp ${IMGUI_DIR}/imgui_tables.cpp
  ${IMGUI_DIR}/imgui_widgets.cpp
  ${IMGUI_DIR}/backends/imgui_impl_glfw.cpp ${IMGUI_DIR}/backends/imgui_impl_opengl3.cpp)
target_include_directories(imgui SYSTEM PUBLIC ${IMGUI_DIR} ${IMGUI_DIR}/backends)
target_compile_definitions(imgui PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_DISABLE_OBSOLETE_FUNCTIONS)

set(APP_SOURCES
  src/main.cpp
  src/app/App.cpp
  src/app/Automation.cpp
  src/ui/SettingsPanel.cpp
  src/ui/UiCache.cpp
  src/ui/UiPass.cpp)

if(EMSCRIPTEN)
  list(APPEND APP_SOURCES src/platform/PlatformWeb.cpp src/element/MeadowCore.cpp)
else()
  list(APPEND APP_SOURCES src/platform/PlatformNative.cpp src/platform/ImageWriter.cpp)
endif()

add_executable(grass ${APP_SOURCES})
target_link_libraries(grass PRIVATE grass_app_core imgui)
target_compile_options(grass PRIVATE -Wall -Wextra)
set_target_properties(grass PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${GRASS_OUTPUT_DIR}")

if(EMSCRIPTEN)
  include("${GRASS_ROOT}/emscripten/web.cmake")
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
  target_link_libraries(imgui PUBLIC PkgConfig::GLFW3 ${GLESv2_LIB})
  target_link_libraries(grass PRIVATE PkgConfig::GLFW3 ${GLESv2_LIB})

  if(GRASS_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(unit_tests
      tests/unit/SettingsTest.cpp
      tests/unit/SkyTest.cpp
      tests/unit/RainTest.cpp
      tests/unit/TerrainTest.cpp
      tests/unit/HeightmapTest.cpp
      tests/unit/LandTest.cpp
      tests/unit/GrowthFieldTest.cpp
      tests/unit/MeadowLandTest.cpp
      tests/unit/WaterTest.cpp
      tests/unit/GrassFieldTest.cpp
      tests/unit/VertexFormatTest.cpp
      tests/unit/CameraTest.cpp
      tests/unit/GroundPickTest.cpp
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
    target_include_directories(unit_tests PRIVATE "${GRASS_ROOT}/src")
    target_link_libraries(unit_tests PRIVATE grass_app_core grass_library GTest::gtest GTest::gtest_main)
    include(GoogleTest)
    gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 30)
  endif()
endif()
