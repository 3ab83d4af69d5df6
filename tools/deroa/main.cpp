// SPDX-License-Identifier: MIT
#include "cli.hpp"

int main(int argc, char** argv) {
  return deroa::cli::run(argc, argv);
}
