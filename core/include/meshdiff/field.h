// SPDX-License-Identifier: MIT
// Scalar fields produced by metrics and consumed by mappings.
#pragma once

#include <string>
#include <vector>

namespace meshdiff {

enum class Location { Vertex, Face };
//! Drives the choice of colormap: signed fields are centred on zero.
//! Magnitude and Signed fields are continuous (Signed: centred maps); a Flags field holds a
//! bitmask per vertex, bit i meaning ScalarField::categories[i], and is drawn by category.
enum class FieldKind { Magnitude, Signed, Flags };
//! Which input a field lives on.
enum class Side { Base, Other };

//! \brief One value per vertex (or face) of the mesh on `side`.
struct ScalarField
{
    std::string name;   //!< report / CSV name: "distance", "gaussian_curvature_base"
    std::string label;  //!< "Distance to OTHER"
    Location location = Location::Vertex;
    Side side = Side::Base;
    FieldKind kind = FieldKind::Magnitude;
    std::string unit;  //!< "length", "1/length^2", "" (dimensionless)
    std::vector<double> values;
    //! FieldKind::Flags: what bit i of a value means ("boundary", "non-manifold", ...).
    std::vector<std::string> categories;
};

}  // namespace meshdiff
