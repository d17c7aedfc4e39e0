# report: calibration certificates and run reports as PDF from the results
# store's record of a run; shared by `imualign report` and the GUI's history
# view. QtGui only (QPdfWriter, QPainter): never QtWidgets.
add_library(report STATIC
  report_files.cpp
  report_data.cpp
  report_layout.cpp
  report_pages.cpp
  report_certificate.cpp
  report_run.cpp
  report_thermal.cpp
  report_thermal.h
  thermal_plot.cpp
  include/imualign/report/thermal_plot.h
  include/imualign/report/report.h
  include/imualign/report/report_data.h
  include/imualign/report/report_pdf.h
  report_layout.h
  report_pages.h
)
add_library(imualign::report ALIAS report)
target_include_directories(report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The PDF's creator field names the software version.
target_compile_definitions(report PRIVATE IMUALIGN_VERSION="${PROJECT_VERSION}")
# core and db are in the public headers (CertificateData); devices only reads
# the recordings and the run manifest.
target_link_libraries(report PUBLIC imualign::core imualign::db Qt6::Core Qt6::Gui PRIVATE imualign::devices)
