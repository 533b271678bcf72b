// SPDX-License-Identifier: MIT
// An allocator that leaves elements uninitialised, so large arrays filled in parallel are first
// touched by the threads that fill them.
#pragma once

#include <memory>
#include <new>
#include <utility>

namespace meshdiff {

//! \brief std::allocator whose argument-less construct() leaves the element as the allocation
//! made it, so a vector of n elements is not written once, on one thread, before the parallel
//! loop that fills it: each page is first touched (and cleared by the kernel) on the thread
//! that computes its elements. On a 515k-query run that is 33 MB less written serially.
//! \pre T is an implicit-lifetime type, and whoever sizes a vector with it assigns every
//! element before reading it (vector(n, value) and resize(n, value) still initialise).
template <class T>
struct UninitializedAllocator : std::allocator<T>
{
    template <class U>
    struct rebind
    {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept
    {
    }
    template <class U>
    void construct(U*) noexcept
    {
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

}  // namespace meshdiff
