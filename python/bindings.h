#pragma once
// The binding functions of the Python module, one per C++ layer (one translation unit each, so a
// change recompiles one file); module.cc calls them in layer order.
#include <pybind11/pybind11.h>

#include "systems/framework/block_registry.h"

namespace braver::python {

namespace py = pybind11;

// InputError, port value conversions of the framework's types, Diagram, DiagramBuilder (blocks
// made through `registry`), Simulator, the Python block's context, blocks(), load_spec().
void BindFramework(py::module_& m, const BlockRegistry& registry);
// Port values of the primitives, sensors, estimators and controllers (their port structs).
void BindBlocks(py::module_& m);
// RobotModel, the plant's port structs, disturbance specs.
void BindPlants(py::module_& m);
// The paper's wirings: walk_loop, run_walk.
void BindDiagrams(py::module_& m);

}  // namespace braver::python
