# A project outside dgap's tree that uses the installed package (tests/install/install_test.sh):
# the planner alone (Eigen + Ipopt), and the baselines (which bring Ceres along).
cmake_minimum_required(VERSION 3.22)
project(dgap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(dgap 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dgap::planner)
add_executable(consumer_baselines baselines_main.cpp)
target_link_libraries(consumer_baselines PRIVATE dgap::baselines)
