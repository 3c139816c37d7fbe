# A program of its own that draws the meadow: built against an installed grass package.
#   cmake -S examples/embed-native -B build/embed -DCMAKE_PREFIX_PATH=DIR && cmake --build build/embed
cmake_minimum_required(VERSION 3.20)
project(embed_native LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(grass 0.2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)

add_executable(embed-native main.cpp)
target_link_libraries(embed-native PRIVATE grass::grass PkgConfig::GLFW3)
target_compile_options(embed-native PRIVATE -Wall -Wextra)
