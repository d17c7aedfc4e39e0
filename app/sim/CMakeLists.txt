# imualign-sim: thin main around devices' SimController.
add_executable(imualign-sim main.cpp)
target_link_libraries(imualign-sim PRIVATE imualign::devices_sim imualign::devices Qt6::Core)
