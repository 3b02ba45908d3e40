add_executable(poly4_demo cpp/poly4_demo.cpp)
target_link_libraries(poly4_demo PRIVATE opencv_poly4)
