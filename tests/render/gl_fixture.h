// SPDX-License-Identifier: MIT
// The render tests' fixture: one headless OpenGL context and renderer per test suite, or a skip
// with the reason where EGL cannot start.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/renderer.h"

class Gl : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        try {
            context_ = std::make_unique<meshdiff::render::HeadlessContext>();
            renderer_ = std::make_unique<meshdiff::render::MeshRenderer>();
        } catch (const meshdiff::render::GraphicsError& e) {
            error_ = e.what();
        }
    }
    static void TearDownTestSuite()
    {
        renderer_.reset();
        context_.reset();
    }
    void SetUp() override
    {
        if (!context_) {
            GTEST_SKIP() << "no headless OpenGL: " << error_;
        }
    }
    static inline std::unique_ptr<meshdiff::render::HeadlessContext> context_;
    static inline std::unique_ptr<meshdiff::render::MeshRenderer> renderer_;
    static inline std::string error_;
};
