# A C++ OpenCV app that uses an installed opencv_poly4 the way users will: through the namespaced
# target, and through the target's first name, which is kept.
cmake_minimum_required(VERSION 3.16)
project(poly4_install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(opencv_poly4 REQUIRED)
add_executable(app app.cpp)
target_link_libraries(app opencv_poly4::opencv_poly4)
add_executable(app_first_name app.cpp)
target_link_libraries(app_first_name opencv_poly4)
