#include <iostream>
#include <string>
#include <vector>

#include "app/cli/Commands.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return tmsarch::cli::runCli(args, std::cout, std::cerr);
}
