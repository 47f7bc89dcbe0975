# A program of a satlayout user, built against the installed package only
# (tests/install: cmake --install, then this project with CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.25)
project(satlayout_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(satlayout CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE satlayout::satlayout)
