// bench/python/peacock_module.cpp is tested from Python: these run its unittest scripts.
#include "tests/bench/python/run_python_test.hpp"

namespace peacock::testing {
namespace {

TEST(PythonModule, ImportsAndStepsAnEpisodeWithItsObservations) { runPythonTest("test_module"); }

TEST(PythonModule, TheEnvironmentHasGymnasiumsResetStepAndSpaces) { runPythonTest("test_gym_api"); }

TEST(PythonModule, TheSameSeedGivesTheCliRecord) { runPythonTest("test_cli_determinism"); }

}  // namespace
}  // namespace peacock::testing
