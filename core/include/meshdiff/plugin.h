// SPDX-License-Identifier: MIT
// The plugin boundary: the ABI stamp, the Registrar a plugin fills, and the entry macro.
//
// A plugin library exports exactly two symbols:
//   meshdiff_abi_v1       a POD AbiStamp, read before any C++ call crosses the boundary;
//   meshdiff_register_v1  a Boost.DLL alias of `void(Registrar&)`.
// Both are written by MESHDIFF_PLUGIN(fn) in the plugin's own translation unit, so the stamp
// records what the *plugin* was compiled with; the registry compares it with core's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

// Boost.DLL must use std::filesystem like core does; set here so no plugin author has to.
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>

#include "meshdiff/build_kind.h"

#include "meshdiff/component.h"
#include "meshdiff/export.h"
#include "meshdiff/mapping.h"
#include "meshdiff/metric.h"
#include "meshdiff/reader.h"
#include "meshdiff/simplifier.h"
#include "meshdiff/version.h"

#if defined(__clang__)
#define MESHDIFF_COMPILER_ID "Clang " __clang_version__
#elif defined(__GNUC__)
#define MESHDIFF_COMPILER_ID "GCC " __VERSION__
#else
#define MESHDIFF_COMPILER_ID "unknown"
#endif

namespace meshdiff {

//! \brief Fixed-layout description of how a library was built. Readable even from a mismatched
//! build because it holds only fixed-size PODs.
struct AbiStamp
{
    std::uint32_t api_version;   //!< MESHDIFF_API_VERSION
    std::uint32_t scalar_bytes;  //!< sizeof(double)
    char compiler[64];           //!< "GCC 12.2.0"
    char build_type[24];         //!< "Release", "Debug+asan"
};

//! The stamp of core itself, to compare a plugin's with.
MESHDIFF_CORE_API const AbiStamp& core_abi_stamp();

using ReaderFactory = std::unique_ptr<Reader> (*)();
using WriterFactory = std::unique_ptr<Writer> (*)();
using MetricFactory = std::unique_ptr<Metric> (*)();
using MappingFactory = std::unique_ptr<Mapping> (*)();
using SimplifierFactory = std::unique_ptr<Simplifier> (*)();

//! \brief What a plugin's register function fills. Owned by core; the plugin only adds to it.
//! Metadata is validated by the registry afterwards, not here, so one bad component does not
//! stop the others of the same library.
class MESHDIFF_CORE_API Registrar
{
public:
    struct Entry
    {
        ComponentInfo info;
        ReaderFactory reader = nullptr;
        WriterFactory writer = nullptr;
        MetricFactory metric = nullptr;
        MappingFactory mapping = nullptr;
        SimplifierFactory simplifier = nullptr;
    };

    void add_reader(ComponentInfo info, ReaderFactory factory);
    void add_writer(ComponentInfo info, WriterFactory factory);
    void add_metric(ComponentInfo info, MetricFactory factory);
    void add_mapping(ComponentInfo info, MappingFactory factory);
    void add_simplifier(ComponentInfo info, SimplifierFactory factory);

    //! Registers T, default-constructed on first use; the kind follows from T's base class
    //! (Reader, Writer, Metric, Mapping or Simplifier).
    template <class T>
    void add(ComponentInfo info)
    {
        if constexpr (std::is_base_of_v<Reader, T>) {
            add_reader(std::move(info), [] { return std::unique_ptr<Reader>(new T); });
        } else if constexpr (std::is_base_of_v<Writer, T>) {
            add_writer(std::move(info), [] { return std::unique_ptr<Writer>(new T); });
        } else if constexpr (std::is_base_of_v<Metric, T>) {
            add_metric(std::move(info), [] { return std::unique_ptr<Metric>(new T); });
        } else if constexpr (std::is_base_of_v<Mapping, T>) {
            add_mapping(std::move(info), [] { return std::unique_ptr<Mapping>(new T); });
        } else {
            static_assert(std::is_base_of_v<Simplifier, T>,
                          "T must derive from Reader, Writer, Metric, Mapping or Simplifier");
            add_simplifier(std::move(info), [] { return std::unique_ptr<Simplifier>(new T); });
        }
    }

    const std::vector<Entry>& entries() const { return entries_; }

private:
    void add(ComponentInfo info, ComponentKind kind, Entry entry);
    std::vector<Entry> entries_;
};

using RegisterFunction = void(Registrar&);

}  // namespace meshdiff

#define MESHDIFF_ABI_STAMP_INIT                                                                 \
    {                                                                                           \
        MESHDIFF_API_VERSION, static_cast<std::uint32_t>(sizeof(double)), MESHDIFF_COMPILER_ID, \
            MESHDIFF_BUILD_KIND                                                                 \
    }

//! \brief A plugin of one component in one line, at namespace scope:
//!   MESHDIFF_PLUGIN_COMPONENT(NormalAngle, {.id = "metric.normal_angle", .display_name = ...});
//! registers class T with that ComponentInfo (its kind from T's base) and declares the entry
//! point. The braces may hold commas: the info is the rest of the arguments.
#define MESHDIFF_PLUGIN_COMPONENT(T, ...)                                      \
    static void meshdiff_register_component_(::meshdiff::Registrar& registrar) \
    {                                                                          \
        registrar.add<T>(::meshdiff::ComponentInfo __VA_ARGS__);               \
    }                                                                          \
    MESHDIFF_PLUGIN(meshdiff_register_component_)

//! Declares a plugin's entry point. Use once per plugin library, at namespace scope.
#define MESHDIFF_PLUGIN(register_fn)                                                 \
    extern "C" BOOST_SYMBOL_EXPORT const ::meshdiff::AbiStamp meshdiff_abi_v1;       \
    extern "C" const ::meshdiff::AbiStamp meshdiff_abi_v1 = MESHDIFF_ABI_STAMP_INIT; \
    BOOST_DLL_ALIAS(register_fn, meshdiff_register_v1)
