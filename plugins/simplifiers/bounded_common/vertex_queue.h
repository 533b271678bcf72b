// SPDX-License-Identifier: MIT
// The decimation queue jade and envelope share.
#pragma once

#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

namespace meshdiff::bounded {

//! \brief Vertices by a key, least first (ties: the lower vertex index), each with at most one
//! live entry.
//!
//! With lazy updates, a change next to a queued vertex only marks it stale; a stale entry is
//! handed out as such when it reaches the top, for the caller to evaluate the vertex again and
//! put it back. That is one evaluation per pop instead of one per neighbour per change. A vertex
//! with no entry is evaluated at once, as it may have one now. Without lazy updates every change
//! asks for the evaluation at once, so the top is always the least current key.
class VertexQueue
{
public:
    VertexQueue(std::size_t n_vertices, bool lazy)
        : stamp_(n_vertices, 0), queued_(n_vertices, 0), stale_(n_vertices, 0), lazy_(lazy)
    {
    }

    //! u's entry is replaced by one of `key`; none when the key is not finite.
    void put(std::uint32_t u, double key)
    {
        drop(u);
        if (std::isfinite(key)) {
            heap_.push({key, u, stamp_[u]});
            queued_[u] = 1;
        }
    }

    //! u's entry, if any, is gone.
    void drop(std::uint32_t u)
    {
        ++stamp_[u];
        queued_[u] = 0;
        stale_[u] = 0;
    }

    //! Something next to u changed. \return whether to evaluate u now (and put it): always
    //! without lazy updates, and with them when u has no entry; otherwise u is marked stale.
    bool changed_near(std::uint32_t u)
    {
        if (lazy_ && queued_[u]) {
            stale_[u] = 1;
            return false;
        }
        return true;
    }

    //! The next live entry, taken off the queue: false when there is none. `stale`: evaluate u
    //! again and put it back before using it.
    bool pop(std::uint32_t& u, double& key, bool& stale)
    {
        while (!heap_.empty()) {
            const Entry e = heap_.top();
            heap_.pop();
            if (e.stamp != stamp_[e.u])
                continue;
            u = e.u;
            key = e.key;
            stale = stale_[u] != 0;
            queued_[u] = 0;
            stale_[u] = 0;
            return true;
        }
        return false;
    }

private:
    struct Entry
    {
        double key;
        std::uint32_t u;
        std::uint32_t stamp;
        bool operator<(const Entry& o) const
        {
            // std::priority_queue pops the largest: invert for the least, ties by vertex index.
            return key != o.key ? key > o.key : u > o.u;
        }
    };
    std::vector<std::uint32_t> stamp_;
    std::vector<std::uint8_t> queued_, stale_;
    bool lazy_;
    std::priority_queue<Entry> heap_;
};

}  // namespace meshdiff::bounded
