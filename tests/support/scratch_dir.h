#pragma once
// A fresh empty directory named after the running test, removed afterwards unless the test
// failed (then it is kept for inspection).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace sbn::test {

class ScratchDir {
 public:
  // `prefix` names the test family in the directory name, e.g. "sbn-tables".
  explicit ScratchDir(const std::string& prefix = "sbn-test") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string test = info ? std::string(info->test_suite_name()) + "-" + info->name() : "no-test";
    for (auto& c : test) c = c == '/' ? '_' : c;  // parameterised names hold '/'
    path_ = std::filesystem::temp_directory_path() / (prefix + "-" + test + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(ScratchDir&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    if (!path_.empty() && !::testing::Test::HasFailure()) std::filesystem::remove_all(path_);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }
  std::string string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace sbn::test
