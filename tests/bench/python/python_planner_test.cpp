// bench/python/python_planner.cpp needs a Python interpreter: test_planners.py drives it
// through the module's run_episode.
#include "tests/bench/python/run_python_test.hpp"

namespace peacock::testing {
namespace {

TEST(PythonPlanner, FliesThroughTheRunnerAndFailsCleanlyOnExceptions) {
  runPythonTest("test_planners");
}

}  // namespace
}  // namespace peacock::testing
