// SPDX-License-Identifier: MIT
#include "animation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "meshdiff/errors.h"

namespace meshdiff::animation {

std::vector<float> reveal_times(const std::vector<double>& values, bool by_magnitude,
                                bool descending, double overflow_threshold)
{
    const std::size_t n = values.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    const auto valid = [&](std::uint32_t i) {
        return mapping::is_valid_value(values[i], overflow_threshold);
    };
    const auto key = [&](std::uint32_t i) {
        return by_magnitude ? std::abs(values[i]) : values[i];
    };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const bool va = valid(a), vb = valid(b);
        if (va != vb) {
            return va;  // valid values first
        }
        if (va && key(a) != key(b)) {
            return descending ? key(a) > key(b) : key(a) < key(b);
        }
        return a < b;
    });
    std::vector<float> t(n, 0.0f);
    for (std::size_t r = 0; r < n; ++r) {
        t[order[r]] = n > 1 ? static_cast<float>(static_cast<double>(r) / (n - 1)) : 0.0f;
    }
    return t;
}

MappingOutput animate(const MappingInput& input, const AnimationSettings& settings)
{
    mapping::check_field(input, "mapping.animation");
    const std::size_t n = input.mesh.n_vertices();
    if (settings.mode == Mode::Blend) {
        if (input.pairs.empty()) {
            throw InvalidInputError(
                "mapping.animation: mode=blend needs the comparison pairs (MappingInput::pairs)");
        }
        if (!input.other) {
            throw InvalidInputError(
                "mapping.animation: mode=blend needs the mesh the pairs lie "
                "on (MappingInput::other)");
        }
        if (input.pairs.size() != n) {
            throw InvalidInputError("mapping.animation: " + std::to_string(input.pairs.size()) +
                                    " comparison pairs, but the mesh has " + std::to_string(n) +
                                    " vertices");
        }
    }
    mapping::Colorized c = mapping::colorize(input.field, settings.colors);
    MappingOutput out;
    mapping::set_colour_bar(out, c);
    out.colors = std::move(c.colors);
    if (settings.mode == Mode::Reveal) {
        out.reveal = reveal_times(input.field.values, input.field.kind == FieldKind::Signed,
                                  settings.descending, settings.colors.overflow_threshold);
    } else {
        out.blend_target.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const ClosestPoint& q = input.pairs[i];
            if (q.face != no_face && q.face >= input.other->n_faces()) {
                throw InvalidInputError("mapping.animation: pair " + std::to_string(i) +
                                        " lies on face " + std::to_string(q.face) +
                                        ", which OTHER does not have");
            }
            out.blend_target.push_back(q.face == no_face ? input.mesh.positions[i]
                                                         : q.point(*input.other));
        }
    }
    return out;
}

}  // namespace meshdiff::animation
