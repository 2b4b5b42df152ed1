#include <iostream>
#include <string>
#include <vector>

#include "bench/cli/cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return peacock::bench::runCli(args, std::cout, std::cerr);
}
