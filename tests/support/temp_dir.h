// A temporary folder of this test process: ctest runs tests in parallel processes (and
// several checkouts may run their suites at once), so fixed names under /tmp would collide.
// Created on first use, removed when the process that made it ends (not by a forked child).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace shipmotion::testing {

inline const std::filesystem::path& testTempRoot() {
  struct Root {
    std::filesystem::path path;
    pid_t owner = ::getpid();
    Root()
        : path(std::filesystem::temp_directory_path() /
               ("shipmotion_tests_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Root() {
      if (::getpid() != owner) return;
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Root root;
  return root.path;
}

// NAME under this process's folder, removed if it exists (not created)
inline std::filesystem::path freshTestDir(const std::string& name) {
  const std::filesystem::path dir = testTempRoot() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace shipmotion::testing
