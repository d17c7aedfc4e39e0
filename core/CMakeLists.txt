# core: the station's mathematics and domain model. Eigen only: no Qt, no
# devices, no database, no widgets.
add_library(core STATIC
  errors.cpp
  budget.cpp
  maneuver.cpp
  response_fit.cpp
  two_axis.cpp
  alignment.cpp
  planner.cpp
  table_model.cpp
)
add_library(imualign::core ALIAS core)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(core PUBLIC Eigen3::Eigen)
target_compile_features(core PUBLIC cxx_std_20)
