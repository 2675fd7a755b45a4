// A broken shader is an error that names the file and carries the driver's info log, never a
// black image: compile errors, link errors, missing files, and a Renderer made from a folder
// with one broken shader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/shader.hpp"
#include "render/shader_sources.hpp"
#include "render_fixtures.hpp"
#include "test_support.hpp"

namespace inbetween::render {
namespace {

const char* kVertex = "#version 330 core\nout vec3 v_colour;\nvoid main() { v_colour = vec3(1); gl_Position = vec4(0); }\n";

TEST(ShaderErrors, CompileErrorNamesTheFileAndCarriesTheInfoLog) {
  auto context = OffscreenContext::create(16, 16);
  ASSERT_TRUE(context.is_ok()) << context.message();
  const ShaderFile broken{"broken.frag", "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1) }\n"};
  auto program = compile_program({"ok.vert", kVertex}, broken);
  ASSERT_FALSE(program.is_ok());
  const std::string header = "broken.frag: compile error:\n";
  ASSERT_EQ(program.message().rfind(header, 0), 0u) << program.message();
  const std::string log = program.message().substr(header.size());
  EXPECT_NE(log.find("error"), std::string::npos) << "the driver's info log is missing: " << program.message();
  EXPECT_NE(log.find("3"), std::string::npos) << "the log should point at line 3: " << log;
}

TEST(ShaderErrors, LinkErrorNamesBothFiles) {
  auto context = OffscreenContext::create(16, 16);
  ASSERT_TRUE(context.is_ok()) << context.message();
  // The fragment stage reads v_colour as a vec4; the vertex stage writes a vec3.
  const ShaderFile fragment{"mismatch.frag",
                            "#version 330 core\nin vec4 v_colour;\nout vec4 o;\nvoid main() { o = v_colour; }\n"};
  auto program = compile_program({"ok.vert", kVertex}, fragment);
  ASSERT_FALSE(program.is_ok());
  EXPECT_NE(program.message().find("ok.vert + mismatch.frag: link error:"), std::string::npos) << program.message();
  EXPECT_NE(program.message().find("v_colour"), std::string::npos) << "no info log: " << program.message();
}

TEST(ShaderErrors, EveryEmbeddedShaderIsThere) {
  for (const char* name : {"capsule.vert", "capsule.frag", "ghost.vert", "ghost.frag", "shadow.vert", "shadow.frag",
                           "sky.vert", "sky.frag", "floor.vert", "floor.frag", "floor_shadow.frag", "overlay.vert",
                           "overlay.frag"})
    EXPECT_NE(embedded_shader(name).find("#version 330 core"), std::string_view::npos) << name;
  auto missing = load_shader("nope.frag", "");
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.message().find("nope.frag"), std::string::npos);
}

TEST(ShaderErrors, RendererFromAFolderWithABrokenShaderFailsWithItsLog) {
  auto context = OffscreenContext::create(64, 64);
  ASSERT_TRUE(context.is_ok()) << context.message();
  const auto folder = ::inbetween::test::scratch_dir("broken_shaders");
  for (const auto& s : embedded_shaders()) {
    std::string text = s.source;
    if (std::string(s.file) == "capsule.frag") text += "\nthis is not GLSL;\n";
    std::ofstream(folder / s.file) << text;
  }
  RendererOptions options;
  options.shader_folder = folder.string();
  auto renderer = Renderer::create(options);
  ASSERT_FALSE(renderer.is_ok()) << "a broken shader must not give a renderer (and a black image)";
  EXPECT_NE(renderer.message().find("capsule.frag: compile error:"), std::string::npos) << renderer.message();
  EXPECT_NE(renderer.message().find((folder / "capsule.frag").string()), std::string::npos) << renderer.message();

  // The same folder without the damage works: the folder path is a real alternative source.
  std::ofstream(folder / "capsule.frag") << embedded_shader("capsule.frag");
  auto fixed = Renderer::create(options);
  EXPECT_TRUE(fixed.is_ok()) << (fixed ? "" : fixed.message());
}

TEST(ShaderErrors, MissingShaderFileNamesThePath) {
  auto context = OffscreenContext::create(16, 16);
  ASSERT_TRUE(context.is_ok()) << context.message();
  RendererOptions options;
  options.shader_folder = ::inbetween::test::scratch_dir("empty_shader_folder").string();
  auto renderer = Renderer::create(options);
  ASSERT_FALSE(renderer.is_ok());
  EXPECT_NE(renderer.message().find("capsule.vert: cannot open shader file"), std::string::npos) << renderer.message();
}

}  // namespace
}  // namespace inbetween::render
