// SPDX-License-Identifier: MIT
// numpy arrays <-> TriangleMesh for the Python module: checked conversion in (one copy, any
// dtype and layout numpy can describe) and read-only views out (no copy).
#pragma once

#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "meshdiff/mesh.h"

namespace meshdiff::python {

//! \brief The Python `meshdiff.Mesh`: an immutable mesh shared with the reports that use it.
struct MeshHandle
{
    std::shared_ptr<const TriangleMesh> mesh;
    std::string name;  //!< the path or URI it was loaded from; "" when built from arrays
};

//! \brief Builds a mesh from V (n x 3, float or integer) and F (m x 3, integer): the values are
//! copied once, straight from the input's buffer with its strides.
//! \throw InvalidInputError "F: row 3 uses vertex 99, but V has 50 rows" and similar (the module
//!        maps it to meshdiff.InputError, a ValueError).
TriangleMesh mesh_from_arrays(const pybind11::handle& V, const pybind11::handle& F);

//! One value per element from a 1-D array (or n x 1): the values of a field.
//! \throw InvalidInputError naming `what` and the row.
std::vector<double> values_from_array(const pybind11::handle& a, std::size_t expected,
                                      const std::string& what);

//! A read-only numpy view of `rows` x `cols` values of type T at `data`, kept alive by `owner`.
template <class T>
pybind11::array readonly_view(const T* data, std::size_t rows, std::size_t cols,
                              const pybind11::handle& owner)
{
    std::vector<pybind11::ssize_t> shape{static_cast<pybind11::ssize_t>(rows)};
    std::vector<pybind11::ssize_t> strides{static_cast<pybind11::ssize_t>(sizeof(T) * cols)};
    if (cols != 1) {
        shape.push_back(static_cast<pybind11::ssize_t>(cols));
        strides.push_back(sizeof(T));
    }
    pybind11::array a(pybind11::dtype::of<T>(), shape, strides, data, owner);
    a.attr("setflags")(pybind11::arg("write") = false);
    return a;
}

}  // namespace meshdiff::python
