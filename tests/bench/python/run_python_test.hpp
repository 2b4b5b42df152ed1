#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/skip_unless_ci.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::testing {

/// Runs one unittest script of tests/bench/python with the built module on its path (as
/// docs/python.md tells a user to) and fails with its output unless every test in it passed.
/// Without the module (no pybind11 or numpy at configure time) it skips, and fails in CI.
inline void runPythonTest(const std::string& script) {
  const std::string module_path = PEACOCK_PYTHON_PATH;
  if (module_path.empty())
    PEACOCK_SKIP_UNLESS_CI(
        "the Python module was not built (pybind11-dev or python3-numpy "
        "missing at configure time)");
  const std::filesystem::path here =
      std::filesystem::path(PEACOCK_SOURCE_DIR) / "tests/bench/python";
  const std::filesystem::path log = uniqueTempPath("peacock_python_test") += ".log";
  // As docs/python.md runs Python: with the pinned libm preloaded, so that OctoMap, FCL and OMPL
  // compute what they compute in peacock-bench.
  const std::string command = "cd '" + here.string() + "' && LD_PRELOAD='" +
                              PEACOCK_PINNED_LIBM_PRELOAD + "' PYTHONPATH='" + module_path + ":" +
                              here.string() + "' PEACOCK_BENCH_EXE='" PEACOCK_BENCH_EXE "' '" +
                              PEACOCK_PYTHON_EXE + "' -m unittest -v " + script + " > '" +
                              log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream output;
  output << in.rdbuf();
  std::filesystem::remove(log);
  EXPECT_EQ(status, 0) << command << "\n" << output.str();
  EXPECT_NE(output.str().find("\nOK"), std::string::npos) << output.str();
}

}  // namespace peacock::testing
