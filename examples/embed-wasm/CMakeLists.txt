# A WebAssembly program of its own that draws the meadow, against the grass package built with
# Emscripten:
#   emcmake cmake -S examples/embed-wasm -B build/embed-wasm -DCMAKE_PREFIX_PATH=DIR -DCMAKE_FIND_ROOT_PATH=DIR
#   cmake --build build/embed-wasm      # then serve build/embed-wasm/ and open index.html
cmake_minimum_required(VERSION 3.20)
project(embed_wasm LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(grass 0.2 CONFIG REQUIRED)

add_executable(embed-wasm main.cpp)
target_link_libraries(embed-wasm PRIVATE grass::grass)
target_compile_options(embed-wasm PRIVATE -Wall -Wextra)
target_link_options(embed-wasm PRIVATE -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sENVIRONMENT=web -sMINIFY_HTML=0)
set_target_properties(embed-wasm PROPERTIES SUFFIX ".js")
configure_file(index.html "${CMAKE_CURRENT_BINARY_DIR}/index.html" COPYONLY)
