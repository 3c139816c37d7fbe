# Emscripten link settings for the web build (Debian's Emscripten 3.1.6). Included by CMakeLists.txt.
# - GLFW 3 and WebGL 2 must be asked for explicitly (3.1.6 defaults to GLFW 2 and WebGL 1).
# - 16 MB of heap to start with: the meadow mallocs about 1 MB (the page 1.1 MB, an element 0.8 MB,
#   at 250,000 and at 1,000,000 blades alike: the blades live on the GPU), and every element has a
#   heap of its own; it grows where a reference field needs more.
# - Linked to .js (not .html: Debian has no html minifier); the page is our own web/index.html.
# - MODULARIZE and EXPORT_ES6: grass.js is an ES module whose factory web/grass-module.js imports,
#   so the page needs no inline script (strict CSP) and leaves no global name. The same module is
#   behind the page and behind <grass-meadow>: the page calls main (callMain, the program with its
#   panel) once it has shown that it is preparing the meadow; each element calls the gm_* entry
#   points of src/element/MeadowCore.cpp (the library and the walker) and never main. The wasm is
#   compiled once a page and instantiated for each user (web/grass-module.js, instantiateWasm).
set(WEB_EXPORTS
  _main _grass_set_map_png _grass_land _grass_grass_at _grass_add_clearing _grass_clearing_error
  _grass_remove_clearing _grass_paint_grass _grass_grass_map_png _grass_grass_map_png_ptr _grass_set _grass_settings _grass_defaults _grass_camera_get _grass_camera_set
  _grass_freeze _grass_stats _grass_request_capture _grass_capture_ptr _grass_capture_width
  _grass_capture_height _grass_reset _grass_free _grass_malloc _grass_height_at _grass_frame_times _grass_gl_errors _grass_memory _grass_probe
  _grass_input_look _grass_input_drag _grass_input_stick _grass_input_ui _grass_input_paint _grass_paint_active _grass_ui_hit _grass_ui_layout _grass_set_touch
  _gm_create _gm_error _gm_destroy _gm_context_lost _gm_context_restored _gm_set _gm_settings _gm_defaults
  _gm_camera _gm_set_camera _gm_keys _gm_look _gm_frame _gm_stats _gm_height_at _gm_request_capture
  _gm_take_capture _gm_capture_ptr _gm_capture_width _gm_capture_height _gm_capture_free _gm_memory
  _gm_malloc _gm_free _gm_set_heightmap_png _gm_set_heightmap_array _gm_clear_heightmap _gm_land
  _gm_set_grass_map_png _gm_set_grass_map_array _gm_clear_grass_map _gm_grass_map_png _gm_grass_map_png_ptr
  _gm_add_clearing _gm_remove_clearing _gm_paint_grass _gm_grass_at _gm_pick _gm_adopt_framebuffer _gm_render_view _gm_lighting _gm_add_mesh _gm_set_mesh_transform
  _gm_set_mesh_visible _gm_remove_mesh _gm_set_tramplers)
list(JOIN WEB_EXPORTS "," WEB_EXPORTS_CSV)
target_link_options(grass PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=16MB -sMAXIMUM_MEMORY=2GB
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createGrassModule -sENVIRONMENT=web
  -sDYNAMIC_EXECUTION=0 -sMINIFY_HTML=0 -sEXIT_RUNTIME=0
  -sEXPORTED_FUNCTIONS=${WEB_EXPORTS_CSV}
  -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,stringToUTF8,lengthBytesUTF8,callMain
  "$<$<CONFIG:Debug>:-sASSERTIONS=2;-g>")
set_target_properties(grass PROPERTIES SUFFIX ".js")

# The page: static files copied next to grass.js / grass.wasm on every build (a target of its own,
# so that editing only web/ or assets/ updates build/web/ too).
file(GLOB WEB_FILES CONFIGURE_DEPENDS "${GRASS_ROOT}/web/*")
file(GLOB ASSET_FILES CONFIGURE_DEPENDS "${GRASS_ROOT}/assets/*")
# examples/embed-web: pages of the element, hosted with the site (examples/embed-web/ under it).
file(GLOB EMBED_WEB_FILES CONFIGURE_DEPENDS "${GRASS_ROOT}/examples/embed-web/*.html")
file(GLOB EMBED_THREE_FILES CONFIGURE_DEPENDS "${GRASS_ROOT}/examples/embed-three/*.html")
add_custom_target(web_page ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory "${GRASS_OUTPUT_DIR}/examples/embed-web"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${WEB_FILES} ${ASSET_FILES} "${GRASS_OUTPUT_DIR}/"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${EMBED_WEB_FILES} "${GRASS_OUTPUT_DIR}/examples/embed-web/"
  COMMENT "Copying the page (web/, assets/, examples/embed-web/) into ${GRASS_OUTPUT_DIR}")
# three.js for examples/embed-three (npm's `three`, a devDependency: not committed, copied from
# node_modules when it is there), served under vendor/three/ with its licence.
set(THREE_DIR "${GRASS_ROOT}/node_modules/three")
if(EXISTS "${THREE_DIR}/build/three.module.js")
  add_custom_target(web_three ALL
    COMMAND ${CMAKE_COMMAND} -E make_directory "${GRASS_OUTPUT_DIR}/vendor/three/addons/controls" "${GRASS_OUTPUT_DIR}/examples/embed-three"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${THREE_DIR}/build/three.module.js" "${THREE_DIR}/build/three.core.js"
            "${THREE_DIR}/LICENSE" "${GRASS_OUTPUT_DIR}/vendor/three/"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${THREE_DIR}/examples/jsm/controls/OrbitControls.js"
            "${GRASS_OUTPUT_DIR}/vendor/three/addons/controls/"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${EMBED_THREE_FILES} "${GRASS_OUTPUT_DIR}/examples/embed-three/"
    COMMENT "Copying three.js (node_modules) and examples/embed-three into ${GRASS_OUTPUT_DIR}")
endif()
# The land example's valley (examples/embed-web/land.html): a 16-bit heightmap made by the
# project's own script, never committed.
find_program(NODE_EXE node REQUIRED)
set(VALLEY_PNG "${GRASS_OUTPUT_DIR}/examples/embed-web/valley.png")
add_custom_command(OUTPUT "${VALLEY_PNG}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${GRASS_OUTPUT_DIR}/examples/embed-web"
  COMMAND "${NODE_EXE}" "${GRASS_ROOT}/scripts/land-png.mjs" "${VALLEY_PNG}" 513
  DEPENDS "${GRASS_ROOT}/scripts/land-png.mjs"
  COMMENT "Making the example valley's heightmap")
add_custom_target(web_land ALL DEPENDS "${VALLEY_PNG}")

