// SPDX-License-Identifier: MIT
// The `gen:` URI reader: built-in analytic shapes (DESIGN §2) for the demo and the tests.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/reader.h"

namespace meshdiff::gen {

//! The parameters of every shape (one spec list; each key's help says which shapes use it).
std::vector<ParamSpec> generator_params();

//! \brief Builds the shape named in `uri` ("gen:NAME" or "gen:NAME?k=v&..."; core has already
//! applied the query to `params`). NAME is sphere (UV), icosphere, torus, cube, plane, bumpy or
//! isosurface. \throw InvalidInputError "gen:foo: unknown shape (known: ...)".
TriangleMesh generate(std::string_view uri, const ParamSet& params);

//! \brief The vertex and face counts generate() will give for `uri` (exact, except the
//! isosurface's, which is bounded from above); nothing for an unknown shape. Never throws.
std::optional<MeshCounts> counts(std::string_view uri, const ParamSet& params);

}  // namespace meshdiff::gen
