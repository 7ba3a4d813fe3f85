# The report's JavaScript and CSS, compiled into the output layer (reportAsset(),
# src/output/report_assets.h), so that report.html and replay.html are single offline files
# and the program needs no files at run time. The vendored libraries are in third_party/
# (third_party/README.md: versions, sources, how to update).
set(SHIPMOTION_ASSET_NAMES uplot.js uplot.css three.js report_plots.js replay.js)
set(SHIPMOTION_ASSET_FILES
    ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js
    ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.min.css
    ${PROJECT_SOURCE_DIR}/third_party/three/three.min.js
    ${PROJECT_SOURCE_DIR}/src/output/report_plots.js
    ${PROJECT_SOURCE_DIR}/src/output/replay.js)
set(SHIPMOTION_ASSET_CPP ${CMAKE_BINARY_DIR}/generated/report_assets.cpp)
# "|" separates the lists: a ";" inside a COMMAND argument would split it
string(REPLACE ";" "|" asset_names "${SHIPMOTION_ASSET_NAMES}")
string(REPLACE ";" "|" asset_files "${SHIPMOTION_ASSET_FILES}")
add_custom_command(
  OUTPUT ${SHIPMOTION_ASSET_CPP}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
  COMMAND ${CMAKE_COMMAND} "-DOUT=${SHIPMOTION_ASSET_CPP}" "-DNAMES=${asset_names}"
          "-DFILES=${asset_files}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${SHIPMOTION_ASSET_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the report's JavaScript and CSS"
  VERBATIM)
target_sources(shipmotion_output PRIVATE ${SHIPMOTION_ASSET_CPP})
