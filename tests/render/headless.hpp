// Test helper: one OSMesa context and renderer per test case; both die at its end (renderer first).
#pragma once

#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "render/context.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"

namespace deixis::test {

struct Headless {
    std::unique_ptr<render::RenderContext> context;
    std::unique_ptr<render::Renderer> renderer;

    explicit Headless(int width = 640, int height = 360) {
        std::string error;
        context = render::createOsmesaContext(width, height, &error);
        INFO(error);
        REQUIRE(context);
        renderer = render::Renderer::create(context->gl(), &error);
        INFO(error);
        REQUIRE(renderer);
    }
    ~Headless() { renderer.reset(); }
    Headless(const Headless&) = delete;
    Headless& operator=(const Headless&) = delete;

    /// What the context shows now, rows top-down.
    render::Image frame() const { return render::readFramebuffer(context->gl(), context->width(), context->height()); }
};

}  // namespace deixis::test
