// The extension module braver._braver; the package braver (python/braver/__init__.py) re-exports it.
#include <pybind11/pybind11.h>

#include "diagrams/block_library.h"
#include "python/bindings.h"

PYBIND11_MODULE(_braver, m) {
  m.doc() = "C++ core of the braver package (pybind11); use `import braver`.";
  static const braver::BlockRegistry registry = braver::MakeBlockLibrary();
  braver::python::BindFramework(m, registry);
  braver::python::BindBlocks(m);
  braver::python::BindPlants(m);
  braver::python::BindDiagrams(m);
}
