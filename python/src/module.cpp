// SPDX-License-Identifier: MIT
// The Python module `meshdiff._meshdiff` (pybind11): the engine's load, compare, simplify,
// render and study behind numpy arrays. meshdiff/__init__.py wraps it with keyword signatures
// and the docstrings generated from the plugins' ParamSpecs.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/render_picture.h"
#include "meshdiff/engine/report.h"
#include "meshdiff/engine/simplify.h"
#include "meshdiff/engine/study.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/version.h"
#include "meshdiff/warnings.h"
#include "long_call.h"
#include "mesh_arrays.h"

namespace py = pybind11;
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace meshdiff::python {

namespace {

// One registry for the process, loaded at import from the folders of DESIGN §1 (found from
// libmeshdiff_core.so, not from /usr/bin/python3). It is never destroyed: plugin code must
// stay loaded as long as anything it made may be alive (STYLE: libraries stay loaded).
// Computations share it; load_plugins() changes it, so it takes the lock alone.
Registry& registry()
{
    static Registry* r = [] {
        auto* reg = new Registry;
        reg->load_default_folders();
        return reg;
    }();
    return *r;
}

std::shared_mutex& registry_mutex()
{
    static std::shared_mutex m;
    return m;
}

// Warning lines from readers and metrics (any thread) wait here for the calling thread.
std::mutex warnings_mutex;
std::vector<std::string> pending_warnings;
PyObject* mesh_warning = nullptr;

PyObject* error_base = nullptr;
PyObject* input_error = nullptr;
PyObject* usage_error = nullptr;
PyObject* computation_error = nullptr;
PyObject* cancelled_error = nullptr;
PyObject* plugin_load_error = nullptr;

// nlohmann JSON -> Python objects (null for the NaN and infinities JSON cannot hold).
py::object to_py(const ordered_json& j)
{
    switch (j.type()) {
        case ordered_json::value_t::null:
            return py::none();
        case ordered_json::value_t::boolean:
            return py::bool_(j.get<bool>());
        case ordered_json::value_t::number_integer:
            return py::int_(j.get<std::int64_t>());
        case ordered_json::value_t::number_unsigned:
            return py::int_(j.get<std::uint64_t>());
        case ordered_json::value_t::number_float:
            return py::float_(j.get<double>());
        case ordered_json::value_t::string:
            return py::str(j.get<std::string>());
        case ordered_json::value_t::array: {
            py::list l;
            for (const auto& e : j) {
                l.append(to_py(e));
            }
            return l;
        }
        case ordered_json::value_t::object: {
            py::dict d;
            for (const auto& [k, v] : j.items()) {
                d[py::str(k)] = to_py(v);
            }
            return d;
        }
        default:
            return py::none();
    }
}

py::object param_value_to_py(const ParamValue& v)
{
    return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

py::object mesh_object(std::shared_ptr<const TriangleMesh> mesh, std::string name)
{
    return py::cast(MeshHandle{std::move(mesh), std::move(name)});
}

// A mesh argument: a Mesh, or a path / URI that is loaded.
struct MeshArg
{
    std::shared_ptr<const TriangleMesh> mesh;  // null: load `name`
    std::string name;
};

MeshArg mesh_arg(const py::handle& obj, const char* what)
{
    if (py::isinstance<MeshHandle>(obj)) {
        const auto& h = obj.cast<const MeshHandle&>();
        return {h.mesh, h.name};
    }
    if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__")) {
        return {nullptr, py::str(py::module_::import("os").attr("fspath")(obj))};
    }
    throw InvalidInputError(std::string(what) + ": expected a meshdiff.Mesh or a path, got " +
                            std::string(py::str(obj.get_type().attr("__name__"))));
}

// What a compare produced, shared by the Report object and the arrays viewing it.
struct ReportHandle
{
    std::shared_ptr<const engine::CompareOutput> out;
    //! to_json(out->report), made once off the GIL: metrics, inputs, settings and to_json read it.
    std::shared_ptr<const ordered_json> json;
};

// Read-only views of ScalarFields (a report's) or NamedFields (a mesh's), kept alive by `owner`.
template <class Field>
py::dict field_views(const std::vector<Field>& fields, const py::handle& owner)
{
    py::dict d;
    for (const auto& f : fields) {
        d[py::str(f.name)] = readonly_view(f.values.data(), f.values.size(), 1, owner);
    }
    return d;
}

py::object interval_tuple(const engine::MetricReport* m, const char* path)
{
    if (!m) {
        return py::none();
    }
    const auto i = m->interval(path);
    return i ? py::object(py::make_tuple(i->lower, i->upper)) : py::object(py::none());
}

py::dict spec_dict(const ParamSpec& s)
{
    py::dict d;
    d["key"] = s.key;
    d["label"] = s.label;
    d["help"] = s.help;
    d["type"] = std::string(to_string(s.type));
    d["default"] = param_value_to_py(s.default_value);
    d["min"] = s.min ? py::object(py::float_(*s.min)) : py::object(py::none());
    d["max"] = s.max ? py::object(py::float_(*s.max)) : py::object(py::none());
    d["choices"] = s.choices;
    d["unit"] = std::string(to_string(s.unit));
    d["advanced"] = s.advanced;
    return d;
}

py::list plugins_list()
{
    std::shared_lock lock(registry_mutex());
    const Registry& reg = registry();
    py::list out;
    for (const ComponentInfo* c : reg.components()) {
        py::dict d;
        d["id"] = c->id;
        d["kind"] = std::string(to_string(c->kind));
        d["name"] = std::string(c->short_name());
        d["display_name"] = c->display_name;
        d["version"] = c->version;
        d["description"] = c->description;
        d["extensions"] = c->extensions;
        d["schemes"] = c->schemes;
        d["file"] = reg.origin(*c);
        d["source"] = reg.origin_source(*c);
        py::list params;
        for (const auto& s : c->params) {
            params.append(spec_dict(s));
        }
        d["params"] = params;
        out.append(d);
    }
    return out;
}

// Without the GIL: the lock waits for running computations to finish, and other Python
// threads go on meanwhile.
std::vector<std::string> load_plugins(const fs::path& dir)
{
    py::gil_scoped_release release;
    std::unique_lock lock(registry_mutex());
    Registry& reg = registry();
    if (!fs::is_directory(dir)) {
        throw InvalidInputError(dir.string() + ": no such folder");
    }
    std::set<std::string> before;
    for (const auto* c : reg.components()) {
        before.insert(c->id);
    }
    const std::size_t errors_before = reg.load_errors().size();
    reg.load_directory(dir, {}, "load_plugins");
    if (reg.load_errors().size() > errors_before) {
        const LoadError& e = reg.load_errors()[errors_before];
        throw PluginLoadError(e.path + ": " + e.reason);
    }
    std::vector<std::string> added;
    for (const auto* c : reg.components()) {
        if (!before.count(c->id)) {
            added.push_back(c->id);
        }
    }
    return added;
}

// A component named by the caller: an unknown name is a wrong call (UsageError), as the
// command line's usage errors, not a failed computation.
void require_components(const Registry& reg, ComponentKind kind,
                        const std::vector<std::string>& names)
{
    for (const auto& name : names) {
        try {
            reg.find(kind, name);
        } catch (const Error& e) {
            throw ParamError(e.what());
        }
    }
}

MeshHandle load(const std::string& path, const ParamOverrides& params, int threads,
                const py::object& progress)
{
    auto mesh = long_call(progress, [&](Progress& p) {
        std::shared_lock lock(registry_mutex());
        registry().check_overrides(params);
        return std::make_shared<const TriangleMesh>(
            load_mesh(registry(), path, params, p, threads));
    });
    return {std::move(mesh), path};
}

void save(const MeshHandle& mesh, const fs::path& path, const ParamOverrides& params)
{
    const std::shared_ptr<const TriangleMesh> m = mesh.mesh;
    long_call(py::none(), [&](Progress&) {
        std::shared_lock lock(registry_mutex());
        registry().check_overrides(params);
        save_mesh(registry(), *m, path, params);
        return true;
    });
}

ReportHandle compare(const py::handle& base_obj, const py::handle& other_obj,
                     const std::vector<std::string>& metrics, const ParamOverrides& params,
                     bool both_directions, std::uint64_t seed, int threads, int bins,
                     const std::vector<std::string>& stats_exclude, double overflow_threshold,
                     bool keep_fields, const py::object& progress)
{
    MeshArg base = mesh_arg(base_obj, "base");
    MeshArg other = mesh_arg(other_obj, "other");
    engine::CompareSettings s;
    s.base = base.name.empty() ? "BASE" : base.name;
    s.other = other.name.empty() ? "OTHER" : other.name;
    s.metrics = metrics;
    s.overrides = params;
    s.both_directions = both_directions;
    s.seed = seed;
    s.threads = threads;
    if (bins < 1 || bins > 100000) {
        throw ParamError("bins must be in [1, 100000], got " + std::to_string(bins));
    }
    s.bins = bins;
    s.stats_exclude = engine::stats_exclude_bits(stats_exclude);
    if (!(overflow_threshold > 0) || !std::isfinite(overflow_threshold)) {
        throw ParamError("overflow_threshold must be a finite number > 0");
    }
    s.overflow_threshold = overflow_threshold;
    s.keep_fields = keep_fields;
    return long_call(progress, [&](Progress& p) {
        std::shared_lock lock(registry_mutex());
        Registry& reg = registry();
        reg.check_overrides(params);
        require_components(reg, ComponentKind::Metric, metrics);
        auto with_json = [](engine::CompareOutput out) {
            auto shared = std::make_shared<const engine::CompareOutput>(std::move(out));
            return ReportHandle{
                shared, std::make_shared<const ordered_json>(engine::to_json(shared->report))};
        };
        if (!base.mesh && !other.mesh) {
            // Both from files: the very run of `meshdiff compare`, load timing included.
            return with_json(engine::run_compare(reg, s, p));
        }
        const auto t0 = std::chrono::steady_clock::now();
        if (!base.mesh) {
            base.mesh =
                std::make_shared<const TriangleMesh>(load_mesh(reg, base.name, params, p, threads));
        }
        if (!other.mesh) {
            other.mesh = std::make_shared<const TriangleMesh>(
                load_mesh(reg, other.name, params, p, threads));
        }
        const double load_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return with_json(engine::compare_meshes(reg, base.mesh, *other.mesh, s, p, load_s));
    });
}

py::tuple simplify(const py::handle& input_obj, const std::string& method, const std::string& kind,
                   const py::object& value, const ParamOverrides& params,
                   const py::object& progress)
{
    MeshArg input = mesh_arg(input_obj, "mesh");
    engine::TargetSpec target;
    if (kind == "faces") {
        target.kind = SimplifyTarget::Kind::FaceCount;
        target.value = value.cast<double>();
    } else if (kind == "ratio") {
        target.kind = SimplifyTarget::Kind::Ratio;
        target.value = value.cast<double>();
    } else if (kind == "max_error") {
        target = py::isinstance<py::str>(value) ? engine::parse_max_error(value.cast<std::string>())
                                                : engine::TargetSpec{SimplifyTarget::Kind::MaxError,
                                                                     value.cast<double>(), false};
    } else {
        throw ParamError("give exactly one of faces, ratio or max_error");
    }
    auto run = long_call(progress, [&](Progress& p) {
        std::shared_lock lock(registry_mutex());
        Registry& reg = registry();
        reg.check_overrides(params);
        require_components(reg, ComponentKind::Simplifier, {method});
        if (!input.mesh) {
            input.mesh =
                std::make_shared<const TriangleMesh>(load_mesh(reg, input.name, params, p));
        } else {
            check_mesh(*input.mesh, input.name.empty() ? "mesh" : input.name);
        }
        return std::make_shared<engine::SimplifyRun>(engine::run_simplify(
            reg, *input.mesh, input.name.empty() ? "mesh" : input.name, method, target, params, p));
    });
    py::dict info = to_py(run->summary);  // time_s, reported_error, warnings, counts, ...
    const py::array origin =
        py::array_t<std::uint32_t>(static_cast<py::ssize_t>(run->result.vertex_origin.size()),
                                   run->result.vertex_origin.data());
    info["vertex_origin"] = origin;
    auto mesh = std::make_shared<const TriangleMesh>(std::move(run->result.mesh));
    return py::make_tuple(mesh_object(std::move(mesh), ""), info);
}

py::array image_array(render::Image image)
{
    auto* owned = new render::Image(std::move(image));
    py::capsule free_image(owned, [](void* p) { delete static_cast<render::Image*>(p); });
    const auto h = static_cast<py::ssize_t>(owned->height());
    const auto w = static_cast<py::ssize_t>(owned->width());
    return py::array_t<std::uint8_t>(
        {h, w, py::ssize_t{4}}, {w * 4, py::ssize_t{4}, py::ssize_t{1}},
        reinterpret_cast<const std::uint8_t*>(owned->pixels().data()), free_image);
}

py::array render_mesh(const MeshHandle& mesh, const py::object& field, const std::string& mapping,
                      const ParamOverrides& params, int width, int height, double azimuth,
                      double elevation, const std::string& shading)
{
    engine::RenderSettings s;
    s.mapping = mapping;
    s.overrides = params;
    s.width = width;
    s.height = height;
    if (width < 16 || height < 16 || width > 8192 || height > 8192) {
        throw ParamError("size must be (width, height) with each in [16, 8192], got (" +
                         std::to_string(width) + ", " + std::to_string(height) + ")");
    }
    if (!(elevation >= -90 && elevation <= 90) || !std::isfinite(azimuth)) {
        throw ParamError("view must be (azimuth, elevation) in degrees, elevation in [-90, 90]");
    }
    s.azimuth = azimuth;
    s.elevation = elevation;
    s.shading = render::parse_shading(shading);
    // A field of the mesh is used in place; values from Python are copied once.
    const NamedField* chosen = nullptr;
    std::optional<NamedField> given;
    if (py::isinstance<py::str>(field)) {
        chosen = &engine::find_vertex_field(*mesh.mesh, field.cast<std::string>(), "mesh");
    } else if (!field.is_none()) {
        // (name, values), as meshdiff.render passes it: the name labels the colour bar
        const auto t = field.cast<py::tuple>();
        given =
            NamedField{py::str(t[0]), values_from_array(t[1], mesh.mesh->n_vertices(), "field")};
        chosen = &*given;
    }
    if (!chosen && !mapping.empty()) {
        throw ParamError("a mapping needs a field (the values to map)");
    }
    const std::shared_ptr<const TriangleMesh> m = mesh.mesh;
    render::Image image = long_call(py::none(), [&](Progress&) {
        std::shared_lock lock(registry_mutex());
        registry().check_overrides(params);
        if (!mapping.empty()) {
            require_components(registry(), ComponentKind::Mapping, {mapping});
        }
        return engine::render_mesh_picture(registry(), *m, chosen, s);
    });
    return image_array(std::move(image));
}

void write_png(const fs::path& path, const py::array& image)
{
    const py::array a = py::array::ensure(image);
    if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4) || a.dtype().kind() != 'u' ||
        a.itemsize() != 1) {
        throw InvalidInputError("image: expected a (height, width, 3 or 4) uint8 array");
    }
    const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
    const auto c = a.shape(2);
    render::Image img(w, h);
    const auto* base = static_cast<const std::uint8_t*>(a.data());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            auto at = [&](py::ssize_t k) {
                return base[y * a.strides(0) + x * a.strides(1) + k * a.strides(2)];
            };
            img.set(x, y, {at(0), at(1), at(2), c == 4 ? at(3) : std::uint8_t{255}});
        }
    }
    img.write_png(path);
}

std::string study(const std::optional<std::string>& spec_text, const fs::path& spec_path,
                  const fs::path& out, int threads, bool quiet, const py::object& progress)
{
    return long_call(progress, [&](Progress& p) {
        std::shared_lock lock(registry_mutex());
        Registry& reg = registry();
        const engine::StudySpec spec =
            engine::parse_study_spec(spec_text ? *spec_text : read_file(spec_path), spec_path, reg);
        const engine::StudyOutput r =
            engine::run_study(reg, spec, out, threads, quiet, std::cerr, p);
        return engine::study_csv(r.rows);
    });
}

// meshdiff errors become the module's exceptions, with the CLI's one-line message.
void translate(std::exception_ptr p)
{
    try {
        if (p) {
            std::rethrow_exception(p);
        }
    } catch (const IOError& e) {
        PyErr_SetString(input_error, e.what());
    } catch (const InvalidInputError& e) {
        PyErr_SetString(input_error, e.what());
    } catch (const ParamError& e) {
        PyErr_SetString(usage_error, e.what());
    } catch (const PluginLoadError& e) {
        PyErr_SetString(plugin_load_error, e.what());
    } catch (const Cancelled& e) {
        PyErr_SetString(cancelled_error, e.what());
    } catch (const Error& e) {
        PyErr_SetString(computation_error, e.what());
    }
}

PyObject* new_exception(py::module_& m, const char* name, py::object bases, const char* doc)
{
    const std::string full = std::string("meshdiff.") + name;
    PyObject* cls = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
    if (!cls) {
        throw py::error_already_set();
    }
    m.add_object(name, py::handle(cls));
    return cls;
}

}  // namespace

void flush_warnings()
{
    std::vector<std::string> lines;
    {
        std::lock_guard lock(warnings_mutex);
        lines.swap(pending_warnings);
    }
    for (const auto& line : lines) {
        if (PyErr_WarnEx(mesh_warning, line.c_str(), 1) != 0) {
            PyErr_Clear();  // warnings turned into errors: the line is dropped, not the result
        }
    }
}

}  // namespace meshdiff::python

PYBIND11_MODULE(_meshdiff, m)
{
    using namespace meshdiff;
    using namespace meshdiff::python;
    m.doc() = "meshdiff's engine (see the meshdiff package for the documented API)";

    py::object builtins = py::module_::import("builtins");
    error_base = new_exception(m, "Error", builtins.attr("Exception"),
                               "Base of every error meshdiff raises on purpose.");
    const auto base = py::reinterpret_borrow<py::object>(error_base);
    input_error = new_exception(m, "InputError", py::make_tuple(base, builtins.attr("ValueError")),
                                "A file, URI or array that cannot be used: unreadable, malformed, "
                                "not finite, an index out of range, an empty mesh.");
    usage_error = new_exception(m, "UsageError", py::make_tuple(base, builtins.attr("ValueError")),
                                "A wrong call: unknown metric, parameter or value out of range.");
    computation_error =
        new_exception(m, "ComputationError", py::make_tuple(base, builtins.attr("RuntimeError")),
                      "A computation that failed (a plugin's error, no OpenGL for render).");
    const auto computation = py::reinterpret_borrow<py::object>(computation_error);
    cancelled_error =
        new_exception(m, "Cancelled", computation, "The progress callable returned False.");
    plugin_load_error = new_exception(m, "PluginLoadError", computation,
                                      "A plugin library that could not be loaded.");
    mesh_warning = PyErr_NewExceptionWithDoc("meshdiff.MeshWarning",
                                             "Input read but not wholly used, and similar notes.",
                                             PyExc_UserWarning, nullptr);
    m.add_object("MeshWarning", py::handle(mesh_warning));
    py::register_exception_translator(&translate);

    set_warning_handler([](const std::string& line) {
        std::lock_guard lock(warnings_mutex);
        pending_warnings.push_back(line);
    });
    registry();
    {
        py::list errors;
        for (const auto& e : registry().load_errors()) {
            errors.append(e.path + ": " + e.reason);
        }
        m.attr("load_errors") = errors;
    }

    py::class_<MeshHandle>(m, "Mesh")
        .def(py::init([](const py::object& V, const py::object& F, const py::object& fields,
                         const py::object& face_fields) {
                 TriangleMesh mesh = mesh_from_arrays(V, F);
                 if (!fields.is_none()) {
                     for (const auto& [k, v] : fields.cast<py::dict>()) {
                         const std::string name = py::str(k);
                         mesh.set_vertex_field(name, values_from_array(v, mesh.n_vertices(),
                                                                       "fields['" + name + "']"));
                     }
                 }
                 if (!face_fields.is_none()) {
                     for (const auto& [k, v] : face_fields.cast<py::dict>()) {
                         const std::string name = py::str(k);
                         mesh.set_face_field(
                             name,
                             values_from_array(v, mesh.n_faces(), "face_fields['" + name + "']"));
                     }
                 }
                 check_mesh(mesh, "Mesh", false);
                 return MeshHandle{std::make_shared<const TriangleMesh>(std::move(mesh)), ""};
             }),
             py::arg("V"), py::arg("F"), py::arg("fields") = py::none(),
             py::arg("face_fields") = py::none())
        .def_property_readonly("V",
                               [](py::object self) {
                                   const auto& h = self.cast<const MeshHandle&>();
                                   return readonly_view(
                                       reinterpret_cast<const double*>(h.mesh->positions.data()),
                                       h.mesh->n_vertices(), 3, self);
                               })
        .def_property_readonly("F",
                               [](py::object self) {
                                   const auto& h = self.cast<const MeshHandle&>();
                                   return readonly_view(
                                       reinterpret_cast<const std::uint32_t*>(h.mesh->faces.data()),
                                       h.mesh->n_faces(), 3, self);
                               })
        .def_property_readonly("fields",
                               [](py::object self) {
                                   return field_views(
                                       self.cast<const MeshHandle&>().mesh->vertex_fields, self);
                               })
        .def_property_readonly("face_fields",
                               [](py::object self) {
                                   return field_views(
                                       self.cast<const MeshHandle&>().mesh->face_fields, self);
                               })
        .def_property_readonly("normals",
                               [](py::object self) -> py::object {
                                   const auto& h = self.cast<const MeshHandle&>();
                                   if (h.mesh->normals.empty())
                                       return py::none();
                                   return readonly_view(
                                       reinterpret_cast<const double*>(h.mesh->normals.data()),
                                       h.mesh->n_vertices(), 3, self);
                               })
        .def_property_readonly("colors",
                               [](py::object self) -> py::object {
                                   const auto& h = self.cast<const MeshHandle&>();
                                   if (h.mesh->colors.empty())
                                       return py::none();
                                   return readonly_view(
                                       reinterpret_cast<const float*>(h.mesh->colors.data()),
                                       h.mesh->n_vertices(), 4, self);
                               })
        .def_property_readonly("n_vertices",
                               [](const MeshHandle& h) { return h.mesh->n_vertices(); })
        .def_property_readonly("n_faces", [](const MeshHandle& h) { return h.mesh->n_faces(); })
        .def_property_readonly("name", [](const MeshHandle& h) { return h.name; })
        .def_property_readonly("bounding_box",
                               [](const MeshHandle& h) {
                                   const Aabb b = bounding_box(*h.mesh);
                                   return py::make_tuple(py::make_tuple(b.min.x, b.min.y, b.min.z),
                                                         py::make_tuple(b.max.x, b.max.y, b.max.z));
                               })
        .def("summary",
             [](const MeshHandle& h) {
                 // topology, area and volume: passes over the whole mesh, off the GIL
                 const auto summary = long_call(py::none(), [&](Progress&) {
                     std::shared_lock lock(registry_mutex());
                     return engine::to_json(engine::mesh_summary(registry(), *h.mesh,
                                                                 h.name.empty() ? "mesh" : h.name));
                 });
                 return to_py(summary);
             })
        .def("__repr__", [](const MeshHandle& h) {
            return "<meshdiff.Mesh " + (h.name.empty() ? std::string() : h.name + ": ") +
                   std::to_string(h.mesh->n_vertices()) + " vertices, " +
                   std::to_string(h.mesh->n_faces()) + " faces>";
        });

    py::class_<ReportHandle>(m, "Report")
        .def_property_readonly("fields",
                               [](py::object self) {
                                   return field_views(
                                       self.cast<const ReportHandle&>().out->vertex_fields, self);
                               })
        .def_property_readonly("face_fields",
                               [](py::object self) {
                                   return field_views(
                                       self.cast<const ReportHandle&>().out->face_fields, self);
                               })
        .def_property_readonly("stats",
                               [](const ReportHandle& r) {
                                   py::dict d;
                                   for (std::size_t i = 0; i < r.out->vertex_fields.size(); ++i) {
                                       if (r.out->vertex_stats[i]) {
                                           d[py::str(r.out->vertex_fields[i].name)] =
                                               to_py(engine::to_json(*r.out->vertex_stats[i]));
                                       }
                                   }
                                   return d;
                               })
        .def_property_readonly(
            "hausdorff",
            [](const ReportHandle& r) -> py::object {
                const auto* h = r.out->report.metric("hausdorff");
                if (!h)
                    return py::none();
                py::dict d;
                for (const char* k : {"base_to_other", "other_to_base", "symmetric"}) {
                    d[k] = interval_tuple(h, k);
                }
                return d;
            })
        .def_property_readonly("metrics",
                               [](const ReportHandle& r) {
                                   ordered_json j = r.json->at("metrics");
                                   j.erase("reverse");  // Report.reverse
                                   return to_py(j);
                               })
        .def_property_readonly("reverse",
                               [](const ReportHandle& r) -> py::object {
                                   const ordered_json& j = r.json->at("metrics");
                                   return j.contains("reverse") ? to_py(j.at("reverse"))
                                                                : py::none();
                               })
        .def_property_readonly("inputs",
                               [](const ReportHandle& r) { return to_py(r.json->at("inputs")); })
        .def_property_readonly("settings",
                               [](const ReportHandle& r) { return to_py(r.json->at("settings")); })
        .def_property_readonly("timings",
                               [](const ReportHandle& r) {
                                   py::dict d;
                                   for (const auto& [k, v] : r.out->report.timings)
                                       d[py::str(k)] = v;
                                   return d;
                               })
        .def_property_readonly(
            "base",
            [](const ReportHandle& r) { return mesh_object(r.out->base, r.out->report.base.path); })
        .def(
            "to_json",
            [](const ReportHandle& r, int indent) { return r.json->dump(indent) + "\n"; },
            py::arg("indent") = 2)
        .def("to_dict", [](const ReportHandle& r) { return to_py(*r.json); })
        .def("to_csv",
             [](const ReportHandle& r) {
                 return engine::fields_csv(*r.out->base, r.out->vertex_fields);
             })
        .def("summary", [](const ReportHandle& r) { return engine::format_report(r.out->report); })
        .def("__repr__", [](const ReportHandle& r) {
            std::string names;
            for (const auto& mr : r.out->report.metrics)
                names += (names.empty() ? "" : ", ") + mr.key;
            return "<meshdiff.Report " + r.out->report.base.path + " vs " +
                   r.out->report.other.path + ": " + names + ">";
        });

    m.def("version", [] { return std::string(version()); });
    m.def("_plugins", &plugins_list);
    m.def("_load_plugins", &load_plugins);
    m.def("_load", &load);
    m.def("_save", &save);
    m.def("_compare", &compare);
    m.def("_simplify", &simplify);
    m.def("_render", &render_mesh);
    m.def("_write_png", &write_png);
    m.def("_study", &study);
}
