# imualign-gui: the operator's window (Qt Widgets).
add_executable(imualign-gui main.cpp)
target_compile_definitions(imualign-gui PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}"
  IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
target_link_libraries(imualign-gui PRIVATE imualign::ui Qt6::Widgets)
add_dependencies(imualign-gui imualign-sim)
