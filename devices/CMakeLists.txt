# devices: adapters behind the station's ports. The libmodbus rate-table
# driver with its register-map loader, the station configuration, and the
# simulated controller's server (devices/sim), the serial IMU readers and
# the raw recorder. QtCore and QtSerialPort: no widgets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)

add_library(devices STATIC
  register_map.cpp
  register_codec.cpp
  rate_table.cpp
  modbus_link.cpp
  modbus_rate_table.cpp
  include/imualign/devices/modbus_rate_table.h
  station_config.cpp
  slot_stream.cpp
  sim/sim_controller.cpp
  sim/sim_controller_registers.cpp
  sim/sim_imus.cpp
  recording.cpp
  imu_reader.cpp
  include/imualign/devices/imu_reader.h
  run_ports.cpp
  live_trace.cpp
  run_manifest.cpp
)
qt_add_resources(devices devices_maps
  PREFIX /imualign/maps
  BASE ${PROJECT_SOURCE_DIR}/resources/maps
  FILES ${PROJECT_SOURCE_DIR}/resources/maps/imualign-sim.json)
add_library(imualign::devices ALIAS devices)
target_include_directories(devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(devices PUBLIC imualign::core Qt6::Core PRIVATE Qt6::SerialPort PkgConfig::MODBUS util)
target_compile_features(devices PUBLIC cxx_std_20)
