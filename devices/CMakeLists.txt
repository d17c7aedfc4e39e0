# devices: adapters behind the interfaces the run engine uses (serial IMU
# readers, raw recorder, ...). QtCore and QtSerialPort; never widgets.
add_library(devices STATIC
  recording.cpp
  imu_reader.cpp
  include/imualign/devices/imu_reader.h
)
add_library(imualign::devices ALIAS devices)
target_include_directories(devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(devices PUBLIC imualign::core Qt6::Core PRIVATE Qt6::SerialPort)
