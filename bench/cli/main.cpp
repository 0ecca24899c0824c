#include "bench/cli/commands.hpp"

int main(int argc, char** argv) {
  return hb::runCli(argc, argv);
}
