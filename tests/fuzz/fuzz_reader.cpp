// SPDX-License-Identifier: MIT
// libFuzzer target for one reader plugin. The plugin's own adapter (plugin.cpp) is compiled into
// this executable, so its MESHDIFF_PLUGIN entry symbol is registered as a builtin: the fuzzer
// exercises exactly the code path the registry runs. Any exception other than meshdiff::Error,
// any sanitizer report and any crash is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "meshdiff/errors.h"
#include "meshdiff/registry.h"

extern "C" const void* meshdiff_register_v1;  // from BOOST_DLL_ALIAS in plugin.cpp

namespace {
meshdiff::Registry* registry = nullptr;
const meshdiff::ComponentInfo* reader = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    registry = new meshdiff::Registry;
    registry->add_builtin(reinterpret_cast<meshdiff::RegisterFunction*>(
                              reinterpret_cast<std::intptr_t>(meshdiff_register_v1)),
                          "fuzz");
    reader = registry->components(meshdiff::ComponentKind::Reader).at(0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const meshdiff::ParamSet params(reader->params);
        const auto mesh =
            registry->reader(*reader).read({"fuzz", bytes}, params, meshdiff::Progress::none());
        meshdiff::check_mesh(mesh, "fuzz");
    } catch (const meshdiff::Error&) {
        // Rejected input: the expected outcome for most fuzz inputs.
    }
    return 0;
}
