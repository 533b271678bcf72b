// SPDX-License-Identifier: MIT
// Symbol visibility for libmeshdiff_core.so.
#pragma once

//! Marks a core type or function as exported from libmeshdiff_core.so, so that vtables, RTTI and
//! `catch` by type work across the core, the apps and every plugin (STYLE §9.6).
#define MESHDIFF_CORE_API __attribute__((visibility("default")))
