#pragma once
// Helpers of the render tests: scratch directories and small scenes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "render/scene.h"

namespace sbn::render::test {

// A fresh directory per test, removed afterwards unless the test failed.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("sbn-render-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~Scratch() {
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path_);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// One sphere of radius r at c, a single material of colour `albedo`.
inline Scene sphere_scene(glm::vec3 c, float r, float albedo, uint32_t segments = 64, uint32_t rings = 32) {
  Scene s;
  uint32_t m = s.add_material({glm::vec4(albedo, albedo, albedo, 1.0f), -1});
  add_uv_sphere(s, glm::scale(glm::translate(glm::mat4(1.0f), c), glm::vec3(r)), m, segments, rings);
  return s;
}

}  // namespace sbn::render::test
