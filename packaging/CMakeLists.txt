# packaging: what `cmake --install` puts on a station PC, the build tree's copy
# of the same data layout, and the Debian package CPack makes of it
# (scripts/package, docs/install.md).
include(GNUInstallDirs)

set(IMUALIGN_PACKAGE_MAINTAINER "imualign developers <imualign-dev@example.org>"
    CACHE STRING "Maintainer field of the Debian package and its changelog")

# The package version: the project version, then the number of commits and the
# revision (0.1.0+git212.1a2b3c4d5e6f), so a later commit of a branch is a
# higher version for dpkg; ".dirty" when the tree has uncommitted changes.
# Without git: 0.1.0+nogit.
execute_process(COMMAND git rev-list --count HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE commit_count OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE count_rc)
if(count_rc EQUAL 0 AND commit_count AND NOT IMUALIGN_SOURCE_REVISION STREQUAL "unknown")
  execute_process(COMMAND git diff --quiet HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  RESULT_VARIABLE dirty_rc ERROR_QUIET)
  set(IMUALIGN_PACKAGE_VERSION "${PROJECT_VERSION}+git${commit_count}.${IMUALIGN_SOURCE_REVISION}")
  if(NOT dirty_rc EQUAL 0)
    string(APPEND IMUALIGN_PACKAGE_VERSION ".dirty")
  endif()
  execute_process(COMMAND git log -1 --format=%aD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE IMUALIGN_PACKAGE_DATE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
else()
  set(IMUALIGN_PACKAGE_VERSION "${PROJECT_VERSION}+nogit")
endif()
if(NOT IMUALIGN_PACKAGE_DATE)
  set(IMUALIGN_PACKAGE_DATE "Thu, 01 Jan 2026 00:00:00 +0000")
endif()

# The data files, staged at build time into <build>/share/imualign so that
# the programs in <build>/bin find them by the installed rule
# (core/data_dir.h: <executable dir>/../share/imualign).
set(data_dirs maps stations profiles orientation db)
set(stage ${CMAKE_BINARY_DIR}/share/imualign)
set(stage_commands)
foreach(d IN LISTS data_dirs)
  list(APPEND stage_commands COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/resources/${d} ${stage}/${d})
endforeach()
add_custom_target(imualign_data ALL ${stage_commands}
                  COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/translations
                  COMMENT "Staging resources/ into share/imualign" VERBATIM)
# Building a program restages them: a stale copy would win over the fresh compiled-in one.
foreach(prog imualign imualign-render imualign-gui imualign-sim)
  add_dependencies(${prog} imualign_data)
endforeach()

# Man pages from the programs' --help texts (help2man), compressed as Debian
# wants them (gzip -9n: no name, no time stamp).
find_program(HELP2MAN help2man)
set(man_pages)
if(HELP2MAN)
  set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
  file(MAKE_DIRECTORY ${man_dir})
  set(summary_imualign "production test station for MEMS IMU gyroscope alignment")
  set(summary_imualign-gui "the IMU alignment station's window")
  set(summary_imualign-sim "simulated rate table and IMUs for the IMU alignment station")
  foreach(prog imualign imualign-gui imualign-sim)
    add_custom_command(OUTPUT ${man_dir}/${prog}.1.gz
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen LC_ALL=C LANG=C LANGUAGE=  # English, whatever the builder's locale
              ${HELP2MAN} --no-info --version-string=${PROJECT_VERSION} "--name=${summary_${prog}}"
              --include=${CMAKE_CURRENT_SOURCE_DIR}/man/${prog}.h2m --output=${man_dir}/${prog}.1 $<TARGET_FILE:${prog}>
      COMMAND gzip -9nf ${man_dir}/${prog}.1
      DEPENDS ${prog} ${CMAKE_CURRENT_SOURCE_DIR}/man/${prog}.h2m
      COMMENT "Man page of ${prog} (help2man)" VERBATIM)
    list(APPEND man_pages ${man_dir}/${prog}.1.gz)
  endforeach()
else()
  message(STATUS "help2man not found: no man pages (scripts/setup installs it)")
endif()

# The changelog Debian wants in every package (a native package's changelog.gz).
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
  COMMAND gzip -9nkf ${CMAKE_CURRENT_BINARY_DIR}/changelog
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
add_custom_target(imualign_package_files ALL DEPENDS ${man_pages} ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)

# What goes where (docs/install.md, "Where the files go").
set(data_dest ${CMAKE_INSTALL_DATADIR}/imualign)
set(doc_dest ${CMAKE_INSTALL_DATADIR}/doc/imualign)
install(TARGETS imualign imualign-gui imualign-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# imualign runs it as <bindir>/../libexec/imualign-render (app/cli/render_exec.cpp).
install(TARGETS imualign-render RUNTIME DESTINATION libexec)
foreach(d IN LISTS data_dirs)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/${d} DESTINATION ${data_dest})
endforeach()
# The translations: whatever the build puts into <build>/share/imualign/translations
# (imualign-gui_<locale>.qm from lrelease), the directory itself when there is none yet.
install(DIRECTORY ${stage}/translations DESTINATION ${data_dest})
install(FILES imualign-gui.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES imualign-gui.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# Debian 12 keeps the package's units in /lib/systemd/system (not /usr/lib).
install(FILES imualign-sync.service DESTINATION /lib/systemd/system)
install(FILES copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${doc_dest})
install(FILES ${PROJECT_SOURCE_DIR}/resources/stations/coil-table-example.json DESTINATION ${doc_dest}/examples/stations)
install(FILES ${PROJECT_SOURCE_DIR}/resources/maps/coil-table-example.json DESTINATION ${doc_dest}/examples/maps)
install(FILES central.json.example DESTINATION ${doc_dest}/examples)

# The Debian package (cpack -G DEB, run by scripts/package).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME imualign)
set(CPACK_PACKAGE_VERSION ${IMUALIGN_PACKAGE_VERSION})
set(CPACK_PACKAGE_CONTACT ${IMUALIGN_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Depends: the shared libraries the programs link (dpkg-shlibdeps), plus what
# Qt loads as plugins, which dpkg-shlibdeps cannot see: the SQLite driver of
# the results database and the platform plugins (xcb for the window,
# offscreen for `imualign report` and plots).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, qt6-qpa-plugins")
# The PostgreSQL driver (db sync, --central); Qt's own translations (its
# standard dialog buttons in the GUI's language); a font with Chinese glyphs
# for --lang zh_CN.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6sql6-psql, qt6-translations-l10n, fonts-noto-cjk | fonts-wqy-microhei")
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY (the project description).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Calibrates the gyroscope axis misalignment and scale factors of MEMS IMUs
on a Modbus rate table: imualign (command line), imualign-gui (the
operator's window), imualign-sim (a simulated station), and the
imualign-sync service that replicates the station's results to a central
PostgreSQL database.")
include(CPack)
