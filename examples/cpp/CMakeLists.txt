# A downstream project of an installed gts (cmake --install build --prefix P):
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=P && cmake --build build-example
#   build-example/paper_step
# It simulates only, so it asks for the core component: Eigen, no NLopt, Ipopt or Ceres.
cmake_minimum_required(VERSION 3.18)
project(gts_example_cpp LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(gts 0.1 REQUIRED COMPONENTS core)
add_executable(paper_step paper_step.cpp)
target_link_libraries(paper_step PRIVATE gts::core)
