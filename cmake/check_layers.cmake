# Fails when a source file includes a header of a layer above its own.
#   cmake -DSHIPMOTION_SOURCE_DIR=<root> -P cmake/check_layers.cmake
# The layers, bottom up, are SHIPMOTION_LAYERS in cmake/layers.cmake: a file in layer k may
# include headers of layers 0..k. tests/, bench/ and scenarios/ sit above every layer.
include(${CMAKE_CURRENT_LIST_DIR}/layers.cmake)

function(shipmotion_layer_of path out_var)
  set(found -1)
  set(rank 0)
  foreach(layer IN LISTS SHIPMOTION_LAYERS)
    shipmotion_layer_dir(${layer} dir)
    if(path MATCHES "^${dir}/")
      set(found ${rank})
    endif()
    math(EXPR rank "${rank} + 1")
  endforeach()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()

set(violations "")
foreach(layer IN LISTS SHIPMOTION_LAYERS)
  shipmotion_layer_dir(${layer} dir)
  shipmotion_layer_of("${dir}/x" own_rank)
  file(GLOB layer_files RELATIVE ${SHIPMOTION_SOURCE_DIR}
       ${SHIPMOTION_SOURCE_DIR}/${dir}/*.h ${SHIPMOTION_SOURCE_DIR}/${dir}/*.cpp)
  foreach(file IN LISTS layer_files)
    file(STRINGS ${SHIPMOTION_SOURCE_DIR}/${file} includes REGEX "^#include \"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      shipmotion_layer_of("${header}" header_rank)
      if(header_rank GREATER own_rank)
        list(GET SHIPMOTION_LAYERS ${header_rank} header_layer)
        string(APPEND violations "  ${file} (layer ${layer}) includes ${header} (layer ${header_layer}, above it)\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "includes that point up the layers (cmake/layers.cmake):\n${violations}")
endif()
message(STATUS "layering: every include points down or across (${SHIPMOTION_LAYERS})")
