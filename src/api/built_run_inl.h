// translateInputErrors() of src/api/built_run.h.
#pragma once

#include "src/scenario/yaml_input.h"

namespace shipmotion::api {

template <typename F>
auto translateInputErrors(F f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const ScenarioError& error) {
    throw InputError(error.what());
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

}  // namespace shipmotion::api
