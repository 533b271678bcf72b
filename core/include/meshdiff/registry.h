// SPDX-License-Identifier: MIT
// The registry: finds plugin libraries, checks them, and owns their components.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/component.h"
#include "meshdiff/errors.h"
#include "meshdiff/export.h"
#include "meshdiff/plugin.h"

namespace boost::dll {
class shared_library;
}

namespace meshdiff {

//! "id.key=value" or "short.key=value" settings from `--set`, applied by Registry::params_for.
using ParamOverrides = std::map<std::string, std::string, std::less<>>;

//! One library (or one component of it) that could not be used, and why.
struct LoadError
{
    std::string path;    //!< the library file
    std::string reason;  //!< "wrong ABI: plugin API 7, core API 1", "reader.off: duplicate id"
};

//! \brief Loads plugins and hands out their components.
//!
//! Loading is best-effort: every failure becomes a LoadError and the other plugins still load.
//! For each library, in order: open it (error_code overload, never throws), check that
//! `meshdiff_abi_v1` exists and equals core's stamp, check `meshdiff_register_v1`, call it with a
//! fresh Registrar (an exception there rejects the whole library), then validate each component
//! (validate_info, unique id, unique extensions are not required). Libraries stay loaded for the
//! registry's lifetime: `libraries_` is the first member, so it is destroyed last.
class MESHDIFF_CORE_API Registry
{
public:
    Registry();
    ~Registry();
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    //! \brief One folder plugins are loaded from, and why it is searched.
    struct Folder
    {
        std::filesystem::path path;
        //! "installed" (next to libmeshdiff_core.so), "user", "MESHDIFF_PLUGIN_PATH" or
        //! "--plugin-dir"; shown by `meshdiff plugins`.
        std::string source;
    };

    //! \brief The folders of DESIGN §1, in load order (the first of two equal ids wins):
    //! 1. `<dir of libmeshdiff_core.so>/meshdiff/plugins`: the installed (or built) plugins,
    //!    found from the core library rather than the executable, so any host (python3, a test
    //!    runner) finds them;
    //! 2. the user's folder: MESHDIFF_USER_PLUGIN_DIR if set (empty: none), else
    //!    `$HOME/.local/lib/meshdiff/plugins`;
    //! 3. every folder of MESHDIFF_PLUGIN_PATH (':'-separated);
    //! 4. `extra` (the command line's --plugin-dir).
    static std::vector<Folder> plugin_folders(const std::vector<std::filesystem::path>& extra = {});
    //! The paths of plugin_folders(extra).
    static std::vector<std::filesystem::path> default_plugin_dirs(
        const std::vector<std::filesystem::path>& extra = {});

    //! \brief Loads every `*.so` of `dir` in name order. A missing folder is not an error; one
    //! that exists but cannot be listed (permissions, not a folder) is a LoadError naming it.
    //! \param kinds empty: every file. Otherwise a file named after a component id of another
    //!        kind (`simplifier.draco.so` when Simplifier is not listed) is skipped; a file of
    //!        any other name loads. Libraries plugins pull in cost start-up time (OpenMesh and
    //!        Draco for the simplifiers: ~10 ms of a compare).
    //! \param source recorded for each component loaded from here (see origin_source).
    void load_directory(const std::filesystem::path& dir,
                        const std::vector<ComponentKind>& kinds = {},
                        const std::string& source = {});
    //! Loads every folder of plugin_folders(extra) with its source.
    void load_default_folders(const std::vector<std::filesystem::path>& extra = {},
                              const std::vector<ComponentKind>& kinds = {});
    //! Loads one library; failures are recorded in load_errors().
    void load_library(const std::filesystem::path& path, const std::string& source = {});
    //! Registers components linked into the program itself (tests, static builds).
    void add_builtin(RegisterFunction* fn, const std::string& origin);

    const std::vector<LoadError>& load_errors() const { return load_errors_; }

    //! Every component, sorted by kind then id; optionally only one kind.
    std::vector<const ComponentInfo*> components(std::optional<ComponentKind> kind = {}) const;
    //! \return the library path or origin a component came from.
    const std::string& origin(const ComponentInfo& info) const;
    //! \return the Folder::source of the folder a component was loaded from; "" for a library
    //! loaded by path or a builtin.
    const std::string& origin_source(const ComponentInfo& info) const;

    //! Finds a component by full id ("metric.distance") or short name ("distance").
    //! \throw Error "no metric 'foo' (known: distance, hausdorff)"
    const ComponentInfo& find(ComponentKind kind, std::string_view name) const;
    const ComponentInfo* try_find(ComponentKind kind, std::string_view name) const;

    //! The reader for a path (by extension, `.gz` looked through) or URI (by scheme).
    //! \throw IOError "no reader for '.xyz' (known: .obj .off .ply)"
    const ComponentInfo& reader_for(std::string_view path_or_uri) const;
    //! The writer for a path by extension. \throw IOError.
    const ComponentInfo& writer_for(std::string_view path) const;

    //! Instances are created once on first use and shared (components are stateless).
    const Reader& reader(const ComponentInfo& info);
    const Writer& writer(const ComponentInfo& info);
    const Metric& metric(const ComponentInfo& info);
    const Mapping& mapping(const ComponentInfo& info);
    const Simplifier& simplifier(const ComponentInfo& info);

    //! The defaults of `info` with the overrides for it ("ID.key" or "SHORT.key") applied.
    //! \throw ParamError for an unknown key of this component or a bad value.
    static ParamSet params_for(const ComponentInfo& info, const ParamOverrides& overrides);

    //! Checks that every key of `overrides` names a loaded component ("ID.key" or "SHORT.key")
    //! and one of its parameters with a valid value: a typo is an error, not an ignored setting.
    //! \throw ParamError "KEY: no component 'ID'" or the error of params_for.
    void check_overrides(const ParamOverrides& overrides) const;

    //! \brief Calls `fn` and tags every exception with the component id: a meshdiff error keeps
    //! its type with "ID: " before its message; any other exception becomes Error.
    template <class F>
    static auto invoke(const ComponentInfo& info, F&& fn) -> decltype(fn());

private:
    struct Slot;
    void add_entries(const std::vector<Registrar::Entry>& entries, const std::string& origin,
                     const std::string& source = {});
    Slot& slot(const ComponentInfo& info);

    std::vector<std::shared_ptr<boost::dll::shared_library>> libraries_;  // first: destroyed last
    std::vector<std::unique_ptr<Slot>> slots_;
    std::vector<LoadError> load_errors_;
    std::set<std::string> loaded_paths_;
};

//! Rethrows the exception in flight tagged with `id` (see Registry::invoke).
[[noreturn]] MESHDIFF_CORE_API void rethrow_tagged(std::string_view id);

template <class F>
auto Registry::invoke(const ComponentInfo& info, F&& fn) -> decltype(fn())
{
    try {
        return fn();
    } catch (...) {
        rethrow_tagged(info.id);
    }
}

}  // namespace meshdiff
