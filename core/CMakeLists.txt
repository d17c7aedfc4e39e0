# core: the station's mathematics and domain model. Eigen, and QtCore privately
# where it pays (the profile's JSON and its SHA-256): no devices, no database,
# no widgets.
add_library(core STATIC
  errors.cpp
  failure_code.cpp
  id_text.cpp
  input_file.cpp
  data_dir.cpp
  budget.cpp
  maneuver.cpp
  response_fit.cpp
  two_axis.cpp
  alignment.cpp
  planner.cpp
  averaging_sizing.cpp
  profile_design.cpp
  imu_frame.cpp
  imu_model.cpp
  allan.cpp
  allan_estimators.cpp
  allan_confidence.cpp
  allan_taus.cpp
  allan_noise.cpp
  allan_io.cpp
  allan_io_text.cpp
  allan_io_parallel.cpp
  allan_io_binary.cpp
  profile.cpp
  profile_thermal.cpp
  table_geometry.cpp
  run_analysis.cpp
  unit_analysis.cpp
  run_completeness.cpp
  run_engine.cpp
  run_engine_steps.cpp
  run_engine_thermal.cpp
  thermal_analysis.cpp
  thermal_soak.cpp
  thermal_model.cpp
  run_engine_positioning.cpp
)
add_library(imualign::core ALIAS core)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
# zlib: gzip-compressed Allan input (allan_io_binary.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads Qt6::Core ZLIB::ZLIB)
target_compile_features(core PUBLIC cxx_std_20)

# The simulated station's physics and the virtual rig: not in production code.
add_subdirectory(sim)
