# The library's layers, bottom up. A layer may use the layers before it in this list, never
# one after it (cmake/check_layers.cmake checks every include; README "Layout" says what
# each holds; api is the public C++ API, include/shipmotion/shipmotion.h). Every layer is src/<layer>/ except forces/, which stays at the top level.
set(SHIPMOTION_LAYERS
    core geometry hydrostatics loading waves hydrodynamics forces simulation analytic scenario output paper
    app api)

function(shipmotion_layer_dir layer out_var)
  if(layer STREQUAL "forces")
    set(${out_var} forces PARENT_SCOPE)
  else()
    set(${out_var} src/${layer} PARENT_SCOPE)
  endif()
endfunction()
