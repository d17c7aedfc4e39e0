cmake_minimum_required(VERSION 3.21)
project(imualign VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Production test station for MEMS IMU gyroscope alignment")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)

# Source revision recorded into results and printed by --version.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE IMUALIGN_SOURCE_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT IMUALIGN_SOURCE_REVISION)
  set(IMUALIGN_SOURCE_REVISION "unknown")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Sql SerialPort Test)

enable_testing()

# In dependency order: each folder uses only those above it
# (docs/architecture.md). app holds the application libraries (station,
# report) and the non-GUI executables; ui holds the widgets and imualign-gui.
add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(db)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(packaging)
add_subdirectory(tests)
