# imualign_add_qtest(<name> SOURCES ... LIBS ... [LABELS ...] [ENV ...] [TIMEOUT s] [RESOURCE_LOCK name])
# One Qt Test executable per unit; registered with CTest under the same name.
function(imualign_add_qtest name)
  cmake_parse_arguments(T "" "TIMEOUT;RESOURCE_LOCK" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${T_ENV}")
  if(T_RESOURCE_LOCK)
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK ${T_RESOURCE_LOCK})
  endif()
endfunction()

# Integration tests over real transports use RESOURCE_LOCK modbus_transports:
# their timeouts are a few hundred ms, and on a 2-core machine two of them side
# by side (with their simulators and Python peers) starve the pty work queue.
# They take turns; unit tests still run in parallel with them.

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(db)
add_subdirectory(fuzz)
add_subdirectory(ui)
add_subdirectory(package)
