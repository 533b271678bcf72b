// SPDX-License-Identifier: MIT
#include "mesh_arrays.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "meshdiff/errors.h"

namespace py = pybind11;

namespace meshdiff::python {

namespace {

// The array behind `obj` without a copy where it already is one (numpy, or anything with the
// array interface or buffer protocol); lists and tuples become a new array.
py::array as_array(const py::handle& obj, const std::string& what)
{
    py::array a = py::array::ensure(obj);
    if (!a) {
        PyErr_Clear();
        throw InvalidInputError(what + ": expected an array, got " +
                                std::string(py::str(obj.get_type().attr("__name__"))));
    }
    return a;
}

std::string shape_text(const py::array& a)
{
    std::ostringstream s;
    s << "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) {
        s << (i ? ", " : "") << a.shape(i);
    }
    s << (a.ndim() == 1 ? ",)" : ")");
    return s.str();
}

std::string dtype_text(const py::array& a)
{
    return py::str(a.dtype());
}

// Calls fn(reader) with a reader of element (i, j) as double (V) or int64 (F) for the dtype.
template <class Out, class Fn>
void with_reader(const py::array& a, const std::string& what, bool integers_only, Fn&& fn)
{
    const char kind = a.dtype().kind();
    const auto size = a.itemsize();
    const char* base = static_cast<const char*>(a.data());
    const py::ssize_t s0 = a.strides(0), s1 = a.ndim() > 1 ? a.strides(1) : 0;
    auto make = [&](auto tag) {
        using T = decltype(tag);
        return [=](py::ssize_t i, py::ssize_t j) {
            T v;
            std::memcpy(&v, base + i * s0 + j * s1, sizeof(T));  // any alignment, any stride
            return static_cast<Out>(v);
        };
    };
    if (kind == 'f' && !integers_only) {
        if (size == 8)
            return fn(make(double{}));
        if (size == 4)
            return fn(make(float{}));
    } else if (kind == 'i') {
        if (size == 8)
            return fn(make(std::int64_t{}));
        if (size == 4)
            return fn(make(std::int32_t{}));
        if (size == 2)
            return fn(make(std::int16_t{}));
        if (size == 1)
            return fn(make(std::int8_t{}));
    } else if (kind == 'u') {
        if (size == 8)
            return fn(make(std::uint64_t{}));
        if (size == 4)
            return fn(make(std::uint32_t{}));
        if (size == 2)
            return fn(make(std::uint16_t{}));
        if (size == 1)
            return fn(make(std::uint8_t{}));
    }
    throw InvalidInputError(
        what + ": dtype " + dtype_text(a) + " is not supported (" +
        (integers_only ? "give int32 or int64 indices" : "give float32 or float64") + ")");
}

void require_rows_of_3(const py::array& a, const std::string& what)
{
    if (a.ndim() != 2 || a.shape(1) != 3) {
        throw InvalidInputError(what + ": expected shape (n, 3), got " + shape_text(a));
    }
}

}  // namespace

TriangleMesh mesh_from_arrays(const py::handle& V_obj, const py::handle& F_obj)
{
    const py::array V = as_array(V_obj, "V");
    const py::array F = as_array(F_obj, "F");
    require_rows_of_3(V, "V");
    require_rows_of_3(F, "F");
    TriangleMesh mesh;
    const auto n = V.shape(0), m = F.shape(0);
    if (n > static_cast<py::ssize_t>(UINT32_MAX)) {
        throw InvalidInputError("V: " + std::to_string(n) + " rows, more than 2^32 - 1");
    }
    mesh.positions.resize(static_cast<std::size_t>(n));
    with_reader<double>(V, "V", false, [&](auto at) {
        for (py::ssize_t i = 0; i < n; ++i) {
            Vec3& p = mesh.positions[static_cast<std::size_t>(i)];
            p = {at(i, 0), at(i, 1), at(i, 2)};
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                std::ostringstream s;
                s.precision(17);
                s << "V: row " << i << " is not finite (" << p.x << ", " << p.y << ", " << p.z
                  << ")";
                throw InvalidInputError(s.str());
            }
        }
    });
    mesh.faces.resize(static_cast<std::size_t>(m));
    with_reader<std::int64_t>(F, "F", true, [&](auto at) {
        for (py::ssize_t i = 0; i < m; ++i) {
            Face& f = mesh.faces[static_cast<std::size_t>(i)];
            for (int c = 0; c < 3; ++c) {
                const std::int64_t v = at(i, c);
                if (v < 0 || v >= n) {
                    throw InvalidInputError("F: row " + std::to_string(i) + " uses vertex " +
                                            std::to_string(v) + ", but V has " + std::to_string(n) +
                                            " rows");
                }
                f[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(v);
            }
        }
    });
    return mesh;
}

std::vector<double> values_from_array(const py::handle& obj, std::size_t expected,
                                      const std::string& what)
{
    const py::array a = as_array(obj, what);
    const bool column = a.ndim() == 2 && a.shape(1) == 1;
    if (!(a.ndim() == 1 || column) || static_cast<std::size_t>(a.shape(0)) != expected) {
        throw InvalidInputError(what + ": expected shape (" + std::to_string(expected) +
                                ",), got " + shape_text(a));
    }
    std::vector<double> out(expected);
    with_reader<double>(a, what, false, [&](auto at) {
        for (std::size_t i = 0; i < expected; ++i) {
            out[i] = at(static_cast<py::ssize_t>(i), 0);
        }
    });
    return out;
}

}  // namespace meshdiff::python
