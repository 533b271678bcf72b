#include "template_name.h"

#include <meshdiff/parallel.h>

namespace template_name {

std::vector<double> compute(const meshdiff::Comparison& cmp, meshdiff::Progress& progress)
{
    const auto pairs = cmp.pairs(meshdiff::NormalCheck::Count, progress);
    std::vector<double> out(pairs.size());
    meshdiff::parallel_for(pairs.size(), cmp.threads(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            out[i] = pairs[i].distance;
        }
    });
    progress.check(1.0, "template_name");
    return out;
}

}  // namespace template_name
