// Capytaine's netCDF results (cpt.export_dataset; classic, 64-bit offset and netCDF-4),
// read with the netCDF C library.
//
// Variables used (Capytaine 2.x names): omega (rad/s); radiating_dof, influenced_dof (dof
// names: "Surge" .. "Yaw", or "<body>__<dof>" for several bodies); added_mass and
// radiation_damping (omega, radiating_dof, influenced_dof); diffraction_force and
// Froude_Krylov_force (complex, omega, wave_direction, influenced_dof), complex = [re, im];
// wave_direction (rad); rho, g, water_depth (scalars); optional hydrostatic_stiffness
// (influenced_dof, radiating_dof), rotation_center (3), body_name. Capytaine's files are
// dimensional and use e^(-i omega t), shipmotion's convention (bem_data.h): no change of
// sign. Dimensions are found by name, in whatever order the file stores them.
#pragma once

#include <optional>
#include <string>

#include "src/hydrodynamics/bem_data.h"

namespace shipmotion {

struct CapytaineReadOptions {
  BemBodySelector body;
  // the point the rotations are about, in the BEM frame (m): the file's rotation_center
  // when it has one; otherwise this one is required (Capytaine's rigid_body_dofs
  // rotation_center, which cpt.export_dataset does not always write).
  std::optional<Vector3> reference_point;
};

// throws std::invalid_argument "FILE: VARIABLE: what is wrong" for a file that cannot be
// opened, is not netCDF or is truncated, lacks a variable, has a NaN, non-increasing
// frequencies or an unknown body; coupling to other bodies is dropped with a warning in
// BemData::warnings.
BemData readCapytaine(const std::string& path, const CapytaineReadOptions& options);

}  // namespace shipmotion
