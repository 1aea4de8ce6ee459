# A downstream project built against an installed hexapod (tests/CMakeLists.txt runs it): it finds
# the package, links hexapod::io, loads a design file and prints its leg lengths.
cmake_minimum_required(VERSION 3.25)
project(hexapod_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hexapod 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexapod::io)
