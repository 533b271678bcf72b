// SPDX-License-Identifier: MIT
#include "meshdiff/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

#include <boost/dll/shared_library.hpp>

#include "meshdiff/log.h"
#include "plugin_preflight.h"

namespace meshdiff {

namespace fs = std::filesystem;

const AbiStamp& core_abi_stamp()
{
    static const AbiStamp stamp = MESHDIFF_ABI_STAMP_INIT;
    return stamp;
}

void Registrar::add(ComponentInfo info, ComponentKind kind, Entry entry)
{
    info.kind = kind;
    entry.info = std::move(info);
    entries_.push_back(std::move(entry));
}

void Registrar::add_reader(ComponentInfo info, ReaderFactory f)
{
    Entry e;
    e.reader = f;
    add(std::move(info), ComponentKind::Reader, std::move(e));
}
void Registrar::add_writer(ComponentInfo info, WriterFactory f)
{
    Entry e;
    e.writer = f;
    add(std::move(info), ComponentKind::Writer, std::move(e));
}
void Registrar::add_metric(ComponentInfo info, MetricFactory f)
{
    Entry e;
    e.metric = f;
    add(std::move(info), ComponentKind::Metric, std::move(e));
}
void Registrar::add_mapping(ComponentInfo info, MappingFactory f)
{
    Entry e;
    e.mapping = f;
    add(std::move(info), ComponentKind::Mapping, std::move(e));
}
void Registrar::add_simplifier(ComponentInfo info, SimplifierFactory f)
{
    Entry e;
    e.simplifier = f;
    add(std::move(info), ComponentKind::Simplifier, std::move(e));
}

// One registered component: its entry, where it came from, and its instance once created.
struct Registry::Slot
{
    Registrar::Entry entry;
    std::string origin;
    std::string source;  // Folder::source, "" when not loaded from a folder
    std::once_flag once;
    std::unique_ptr<Reader> reader;
    std::unique_ptr<Writer> writer;
    std::unique_ptr<Metric> metric;
    std::unique_ptr<Mapping> mapping;
    std::unique_ptr<Simplifier> simplifier;
};

Registry::Registry() = default;

Registry::~Registry()
{
    // Instances are plugin code: destroy them while their libraries are still mapped.
    slots_.clear();
}

namespace {

// The folder of libmeshdiff_core.so itself (dladdr on one of its functions): the installed
// plugins lie beside it whatever the host executable is (python3, a test runner).
fs::path core_library_dir()
{
    Dl_info info{};
    if (::dladdr(reinterpret_cast<const void*>(&core_abi_stamp), &info) == 0 || !info.dli_fname) {
        return {};
    }
    std::error_code ec;
    const fs::path lib = fs::weakly_canonical(fs::path(info.dli_fname), ec);
    return (ec ? fs::path(info.dli_fname) : lib).parent_path();
}

}  // namespace

std::vector<Registry::Folder> Registry::plugin_folders(const std::vector<fs::path>& extra)
{
    std::vector<Folder> dirs;
    if (const fs::path core = core_library_dir(); !core.empty()) {
        dirs.push_back({core / "meshdiff" / "plugins", "installed"});
    }
    if (const char* user = std::getenv("MESHDIFF_USER_PLUGIN_DIR")) {
        if (*user) {
            dirs.push_back({fs::path(user), "user"});
        }
    } else if (const char* home = std::getenv("HOME"); home && *home) {
        dirs.push_back({fs::path(home) / ".local" / "lib" / "meshdiff" / "plugins", "user"});
    }
    if (const char* env = std::getenv("MESHDIFF_PLUGIN_PATH")) {
        std::string_view rest(env);
        while (!rest.empty()) {
            const auto colon = rest.find(':');
            const auto part = rest.substr(0, colon);
            if (!part.empty()) {
                dirs.push_back({fs::path(std::string(part)), "MESHDIFF_PLUGIN_PATH"});
            }
            rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
        }
    }
    for (const auto& e : extra) {
        dirs.push_back({e, "--plugin-dir"});
    }
    return dirs;
}

std::vector<fs::path> Registry::default_plugin_dirs(const std::vector<fs::path>& extra)
{
    std::vector<fs::path> out;
    for (auto& f : plugin_folders(extra)) {
        out.push_back(std::move(f.path));
    }
    return out;
}

void Registry::load_default_folders(const std::vector<fs::path>& extra,
                                    const std::vector<ComponentKind>& kinds)
{
    for (const auto& f : plugin_folders(extra)) {
        log_message(LogLevel::Debug, "plugin folder " + f.path.string() + " (" + f.source + ")");
        load_directory(f.path, kinds, f.source);
    }
}

void Registry::load_directory(const fs::path& dir, const std::vector<ComponentKind>& kinds,
                              const std::string& source)
{
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) {
        return;  // an optional folder (the user's, one of MESHDIFF_PLUGIN_PATH) need not exist
    }
    const std::string where = source.empty() ? std::string("plugin folder") : source + " folder";
    if (!fs::is_directory(st)) {
        load_errors_.push_back({dir.string(), where + " is not a folder: not searched"});
        return;
    }
    // Whether a file name says it holds a component of a kind nobody asked for.
    auto unwanted = [&](const std::string& name) {
        const std::optional<ComponentKind> kind = kind_of_id(name);
        return !kinds.empty() && kind &&
               std::find(kinds.begin(), kinds.end(), *kind) == kinds.end();
    };
    std::vector<fs::path> files;
    fs::directory_iterator it(dir, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const fs::path& p = it->path();
        if (p.extension() == ".so" && !unwanted(p.filename().string())) {
            files.push_back(p);
        }
    }
    if (ec) {
        // Skipped in silence before: a plugin folder the user cannot read hid every plugin in it.
        load_errors_.push_back({dir.string(), "cannot read " + where + ": " + ec.message()});
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        load_library(f, source);
    }
}

void Registry::load_library(const fs::path& path, const std::string& source)
{
    // The same file reached through two folders (exe-relative and --plugin-dir) loads once.
    std::error_code canon_ec;
    const fs::path canonical = fs::weakly_canonical(path, canon_ec);
    if (!loaded_paths_.insert(canon_ec ? path.string() : canonical.string()).second) {
        return;
    }
    const std::string p = path.string();
    auto fail = [&](const std::string& reason) { load_errors_.push_back({p, reason}); };

    // Checked before dlopen: a truncated ELF died of SIGBUS inside it, and a plugin whose static
    // constructor crashes or hangs ended the run without a word (see plugin_preflight.h).
    if (const std::string why = detail::elf_problem(path); !why.empty()) {
        fail("not a loadable library: " + why);
        return;
    }
    if (const std::string why = detail::preflight_problem(path); !why.empty()) {
        fail(why);
        return;
    }
    // dlopen first for its dlerror() text (Boost.DLL's error code said "Bad file descriptor"
    // for every failure); the shared_library below then takes its own reference.
    ::dlerror();
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = ::dlerror();
        fail("not a loadable library: " + std::string(why ? why : "unknown reason"));
        return;
    }
    struct Handle
    {
        void* h;
        ~Handle() { ::dlclose(h); }
    } own{handle};
    std::error_code ec;
    auto lib = std::make_shared<boost::dll::shared_library>(
        path, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    if (ec || !lib->is_loaded()) {
        fail("not a loadable library: " + (ec ? ec.message() : std::string("unknown reason")));
        return;
    }
    const auto* stamp_ptr = static_cast<const AbiStamp*>(::dlsym(handle, "meshdiff_abi_v1"));
    if (!stamp_ptr) {
        fail("no ABI stamp (symbol meshdiff_abi_v1): not a meshdiff plugin");
        return;
    }
    const AbiStamp& stamp = *stamp_ptr;
    const AbiStamp& core = core_abi_stamp();
    if (stamp.api_version != core.api_version) {
        fail("wrong ABI: plugin API version " + std::to_string(stamp.api_version) +
             ", core API version " + std::to_string(core.api_version));
        return;
    }
    if (stamp.scalar_bytes != core.scalar_bytes) {
        fail("wrong ABI: plugin scalar size " + std::to_string(stamp.scalar_bytes));
        return;
    }
    auto field = [](const char* s, std::size_t n) { return std::string(s, strnlen(s, n)); };
    const std::string pc = field(stamp.compiler, sizeof stamp.compiler);
    const std::string pb = field(stamp.build_type, sizeof stamp.build_type);
    if (pc != field(core.compiler, sizeof core.compiler) ||
        pb != field(core.build_type, sizeof core.build_type)) {
        fail("wrong ABI: plugin built with " + pc + " (" + pb + "), core with " +
             field(core.compiler, sizeof core.compiler) + " (" +
             field(core.build_type, sizeof core.build_type) + ")");
        return;
    }
    // The entry point is a Boost.DLL alias: a data symbol holding the function's address, which
    // a broken plugin may leave null (it was called without a check).
    auto* const* entry =
        static_cast<RegisterFunction* const*>(::dlsym(handle, "meshdiff_register_v1"));
    if (!entry) {
        fail("no entry point (symbol meshdiff_register_v1)");
        return;
    }
    if (!*entry) {
        fail("the entry point meshdiff_register_v1 is a null pointer");
        return;
    }
    Registrar registrar;
    try {
        (*entry)(registrar);
    } catch (const std::exception& e) {
        fail(std::string("threw while registering: ") + e.what());
        return;
    } catch (...) {
        fail("threw while registering: unknown exception");
        return;
    }
    libraries_.push_back(lib);
    add_entries(registrar.entries(), p, source);
}

void Registry::add_builtin(RegisterFunction* fn, const std::string& origin)
{
    Registrar registrar;
    try {
        fn(registrar);
    } catch (const std::exception& e) {
        load_errors_.push_back({origin, std::string("threw while registering: ") + e.what()});
        return;
    }
    add_entries(registrar.entries(), origin);
}

void Registry::add_entries(const std::vector<Registrar::Entry>& entries, const std::string& origin,
                           const std::string& source)
{
    std::string added;
    for (const auto& e : entries) {
        try {
            validate_info(e.info);
        } catch (const ParamError& err) {
            load_errors_.push_back({origin, std::string("invalid metadata: ") + err.what()});
            continue;
        }
        const bool has_factory = e.reader || e.writer || e.metric || e.mapping || e.simplifier;
        if (!has_factory) {
            load_errors_.push_back({origin, e.info.id + ": no factory"});
            continue;
        }
        auto dup = std::find_if(slots_.begin(), slots_.end(),
                                [&](const auto& s) { return s->entry.info.id == e.info.id; });
        if (dup != slots_.end()) {
            load_errors_.push_back({origin, e.info.id + ": duplicate id (already loaded from " +
                                                (*dup)->origin + ")"});
            continue;
        }
        auto slot = std::make_unique<Slot>();
        slot->entry = e;
        slot->origin = origin;
        slot->source = source;
        slots_.push_back(std::move(slot));
        added += (added.empty() ? "" : ", ") + e.info.id;
    }
    if (log_enabled(LogLevel::Debug)) {
        log_message(LogLevel::Debug, "plugin " + origin + ": " +
                                         (added.empty() ? std::string("nothing registered")
                                                        : "registered " + added));
    }
}

std::vector<const ComponentInfo*> Registry::components(std::optional<ComponentKind> kind) const
{
    std::vector<const ComponentInfo*> out;
    for (const auto& s : slots_) {
        if (!kind || s->entry.info.kind == *kind) {
            out.push_back(&s->entry.info);
        }
    }
    std::sort(out.begin(), out.end(), [](const ComponentInfo* a, const ComponentInfo* b) {
        return std::tie(a->kind, a->id) < std::tie(b->kind, b->id);
    });
    return out;
}

const std::string& Registry::origin(const ComponentInfo& info) const
{
    for (const auto& s : slots_) {
        if (&s->entry.info == &info) {
            return s->origin;
        }
    }
    throw Error(info.id + ": not a component of this registry");
}

const std::string& Registry::origin_source(const ComponentInfo& info) const
{
    for (const auto& s : slots_) {
        if (&s->entry.info == &info) {
            return s->source;
        }
    }
    throw Error(info.id + ": not a component of this registry");
}

const ComponentInfo* Registry::try_find(ComponentKind kind, std::string_view name) const
{
    for (const auto& s : slots_) {
        const auto& info = s->entry.info;
        if (info.kind == kind && (info.id == name || info.short_name() == name)) {
            return &info;
        }
    }
    return nullptr;
}

const ComponentInfo& Registry::find(ComponentKind kind, std::string_view name) const
{
    if (const auto* info = try_find(kind, name)) {
        return *info;
    }
    std::string known;
    for (const auto* c : components(kind)) {
        known += (known.empty() ? "" : ", ") + std::string(c->short_name());
    }
    throw Error("no " + std::string(to_string(kind)) + " '" + std::string(name) +
                "' (known: " + (known.empty() ? "none loaded" : known) + ")");
}

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

// ".ply" for "a/b/Cow.PLY.gz".
std::string format_extension(std::string_view path)
{
    fs::path p{std::string(path)};
    std::string ext = lower(p.extension().string());
    if (ext == ".gz") {
        ext = lower(p.stem().extension().string());
    }
    return ext;
}

}  // namespace

const ComponentInfo& Registry::reader_for(std::string_view path_or_uri) const
{
    const auto colon = path_or_uri.find(':');
    if (colon != std::string_view::npos && colon > 1) {
        const auto scheme = lower(std::string(path_or_uri.substr(0, colon)));
        for (const auto* c : components(ComponentKind::Reader)) {
            if (std::find(c->schemes.begin(), c->schemes.end(), scheme) != c->schemes.end()) {
                return *c;
            }
        }
    }
    const std::string ext = format_extension(path_or_uri);
    std::set<std::string> known;
    for (const auto* c : components(ComponentKind::Reader)) {
        for (const auto& e : c->extensions) {
            if (e == ext) {
                return *c;
            }
            known.insert(e);
        }
    }
    std::string list;
    for (const auto& k : known) {
        list += " " + k;
    }
    throw IOError(std::string(path_or_uri) + ": no reader for '" + (ext.empty() ? "(none)" : ext) +
                  "' (known:" + (list.empty() ? " none loaded" : list) + ")");
}

const ComponentInfo& Registry::writer_for(std::string_view path) const
{
    const std::string ext = format_extension(path);
    std::set<std::string> known;
    for (const auto* c : components(ComponentKind::Writer)) {
        for (const auto& e : c->extensions) {
            if (e == ext) {
                return *c;
            }
            known.insert(e);
        }
    }
    std::string list;
    for (const auto& k : known) {
        list += " " + k;
    }
    throw IOError(std::string(path) + ": no writer for '" + (ext.empty() ? "(none)" : ext) +
                  "' (known:" + (list.empty() ? " none loaded" : list) + ")");
}

Registry::Slot& Registry::slot(const ComponentInfo& info)
{
    for (auto& s : slots_) {
        if (&s->entry.info == &info || s->entry.info.id == info.id) {
            return *s;
        }
    }
    throw Error(info.id + ": not a component of this registry");
}

namespace {

template <class T, class F>
const T& instance(std::once_flag& once, std::unique_ptr<T>& ptr, F factory,
                  const ComponentInfo& info)
{
    if (!factory) {
        throw Error(info.id + ": is a " + std::string(to_string(info.kind)) +
                    ", not the kind asked for");
    }
    std::call_once(once, [&] { ptr = Registry::invoke(info, [&] { return factory(); }); });
    if (!ptr) {
        throw Error(info.id + ": factory returned nothing");
    }
    return *ptr;
}

}  // namespace

const Reader& Registry::reader(const ComponentInfo& info)
{
    auto& s = slot(info);
    return instance(s.once, s.reader, s.entry.reader, info);
}
const Writer& Registry::writer(const ComponentInfo& info)
{
    auto& s = slot(info);
    return instance(s.once, s.writer, s.entry.writer, info);
}
const Metric& Registry::metric(const ComponentInfo& info)
{
    auto& s = slot(info);
    return instance(s.once, s.metric, s.entry.metric, info);
}
const Mapping& Registry::mapping(const ComponentInfo& info)
{
    auto& s = slot(info);
    return instance(s.once, s.mapping, s.entry.mapping, info);
}
const Simplifier& Registry::simplifier(const ComponentInfo& info)
{
    auto& s = slot(info);
    return instance(s.once, s.simplifier, s.entry.simplifier, info);
}

void Registry::check_overrides(const ParamOverrides& overrides) const
{
    for (const auto& [k, v] : overrides) {
        const std::string id = k.substr(0, k.rfind('.'));
        const ComponentInfo* hit = nullptr;
        for (const auto* c : components()) {
            if (c->id == id || (id.find('.') == std::string::npos && c->short_name() == id)) {
                hit = c;
                break;
            }
        }
        if (!hit) {
            throw ParamError(k + ": no component '" + id + "'");
        }
        params_for(*hit, {{k, v}});
    }
}

ParamSet Registry::params_for(const ComponentInfo& info, const ParamOverrides& overrides)
{
    ParamSet set(info.params);
    const std::string full = info.id + ".";
    const std::string shrt = std::string(info.short_name()) + ".";
    for (const auto& [k, v] : overrides) {
        std::string_view key;
        if (k.rfind(full, 0) == 0) {
            key = std::string_view(k).substr(full.size());
        } else if (k.rfind(shrt, 0) == 0 && k.find('.', shrt.size()) == std::string::npos) {
            key = std::string_view(k).substr(shrt.size());
        } else {
            continue;
        }
        try {
            set.set_text(key, v);
        } catch (const ParamError& e) {
            throw ParamError(info.id + "." + e.what());
        }
    }
    return set;
}

void rethrow_tagged(std::string_view id)
{
    const std::string tag = std::string(id) + ": ";
    try {
        throw;
    } catch (const Cancelled&) {
        throw;
    } catch (const IOError& e) {
        throw IOError(tag + e.what());
    } catch (const InvalidInputError& e) {
        throw InvalidInputError(tag + e.what());
    } catch (const ParamError& e) {
        throw ParamError(tag + e.what());
    } catch (const PluginLoadError& e) {
        throw PluginLoadError(tag + e.what());
    } catch (const Error& e) {
        throw Error(tag + e.what());
    } catch (const std::bad_alloc&) {
        throw Error(tag + "out of memory");
    } catch (const std::exception& e) {
        throw Error(tag + e.what());
    } catch (...) {
        throw Error(tag + "unknown exception");
    }
}

}  // namespace meshdiff
