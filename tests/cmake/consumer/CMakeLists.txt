# A site's module built against an installed jamcampaign: find_package gives jam::core.
cmake_minimum_required(VERSION 3.25)
project(jam_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(jamcampaign 0.1 REQUIRED)
add_executable(two_grains two_grains.cpp)
target_link_libraries(two_grains PRIVATE jam::core)
