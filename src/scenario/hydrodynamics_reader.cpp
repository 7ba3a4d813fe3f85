// The scenario's vessel.hydrodynamics key: BEM results (Capytaine, WAMIT) for the hull.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "src/hydrodynamics/capytaine_reader.h"
#include "src/hydrodynamics/wamit_reader.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/section_readers.h"

namespace shipmotion::scenario_input {

namespace {

BemBodySelector readBody(const InputNode& node, HydrodynamicsSpec& spec) {
  BemBodySelector body;
  const auto b = node.optionalChild("body");
  if (!b) return body;
  const std::string text = b->asString();
  if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
    body.index = static_cast<int>(wholeNumber(*b, 1, 1000, " (the first body is 1)"));
    spec.body_index = body.index;
  } else {
    body.name = text;
    spec.body_name = text;
  }
  return body;
}

}  // namespace

HydrodynamicsSpec readHydrodynamics(const InputNode& node) {
  node.requireMap("hydrodynamics: {file, format: capytaine|wamit, origin, ...}");
  node.checkKeys({"file", "format", "body", "radiation", "excitation", "hydrostatics", "origin",
                  "rotation_centre", "ulen", "memory_duration", "memory_time_step",
                  "fit_tolerance"});
  HydrodynamicsSpec spec;
  spec.format = node.child("format", "capytaine or wamit").asChoice({"capytaine", "wamit"});
  const InputNode file = node.child("file", "BEM results, relative to the scenario file");
  spec.file = resolvePath(node, file.asString());
  if (const auto r = node.optionalChild("radiation")) {
    spec.radiation = r->asChoice({"convolution", "state_space"}) == "state_space"
                         ? HydrodynamicsSpec::Radiation::kStateSpace
                         : HydrodynamicsSpec::Radiation::kConvolution;
  }
  if (const auto e = node.optionalChild("excitation")) {
    spec.excitation = e->asChoice({"linear", "nonlinear_froude_krylov"}) == "linear"
                          ? HydrodynamicsSpec::Excitation::kLinear
                          : HydrodynamicsSpec::Excitation::kNonlinearFroudeKrylov;
  }
  if (const auto h = node.optionalChild("hydrostatics")) {
    if (h->asChoice({"nonlinear", "linear"}) == "linear") {
      // the exact Froude-Krylov integral counts the incident wave's hydrostatic pressure
      // over the instantaneous wetted hull, the linear restoring the calm-water part about
      // the equilibrium: together the pressure would be taken once exactly and once linearly
      if (spec.excitation == HydrodynamicsSpec::Excitation::kNonlinearFroudeKrylov) {
        h->fail(
            "linear hydrostatics need excitation: linear (the data's Froude-Krylov + "
            "diffraction); with excitation: nonlinear_froude_krylov use hydrostatics: nonlinear");
      }
      spec.hydrostatics = HydrodynamicsSpec::Hydrostatics::kLinear;
    }
  }
  spec.origin = node.child("origin", "[x, y, z] m in B: the BEM frame's origin, on the waterline")
                    .asVector3("[x, y, z] m in B");
  if (const auto c = node.optionalChild("rotation_centre"))
    spec.rotation_centre = c->asVector3("[x, y, z] m in the BEM frame");
  spec.ulen = rangedNumberOr(node, "ulen", positive("m, WAMIT's ULEN"), 1.0);
  spec.memory_duration =
      rangedNumberOr(node, "memory_duration", {1.0, 600.0, false, false, "s"}, 40.0);
  spec.memory_time_step =
      rangedNumberOr(node, "memory_time_step", {1e-3, 1.0, false, false, "s"}, 0.05);
  if (spec.memory_duration / spec.memory_time_step > 1e5)
    node.child("memory_time_step", "").fail("memory_duration / memory_time_step must be <= 1e5");
  spec.fit_tolerance =
      rangedNumberOr(node, "fit_tolerance", {1e-6, 0.5, false, false, "of K's peak"}, 0.005);
  const BemBodySelector body = readBody(node, spec);
  if (spec.format == "capytaine" && !std::filesystem::is_regular_file(spec.file))
    file.fail("no such file: " + spec.file);
  try {
    if (spec.format == "capytaine") {
      CapytaineReadOptions options;
      options.body = body;
      options.reference_point = spec.rotation_centre;
      spec.data = std::make_shared<BemData>(readCapytaine(spec.file, options));
    } else {
      WamitReadOptions options;
      options.body = body;
      options.ulen = spec.ulen;
      spec.data = std::make_shared<BemData>(readWamit(spec.file, options));
    }
  } catch (const std::exception& error) {
    file.fail(error.what());
  }
  return spec;
}

}  // namespace shipmotion::scenario_input
