# A program outside xstiff's build that uses the installed stiffness plugin:
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=P && cmake --build /tmp/consumer
#   /tmp/consumer/consumer examples/consumer/double_pendulum_stiff.xml
cmake_minimum_required(VERSION 3.18)
project(xstiff_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(xstiff 0.1 CONFIG REQUIRED)  # and, through it, mujoco and Eigen3
add_executable(consumer main.cc c_api.c)
target_link_libraries(consumer PRIVATE xstiff::stiffness)
