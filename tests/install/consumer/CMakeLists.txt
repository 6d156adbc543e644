cmake_minimum_required(VERSION 3.25)
project(glance_consumer LANGUAGES CXX)
# A C++17 project: glance::glance raises it to C++20 (an interface feature of the target).
set(CMAKE_CXX_STANDARD 17)
find_package(glance 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE glance::glance)
