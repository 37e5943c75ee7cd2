// SPDX-License-Identifier: BSD-3-Clause
// A consumer of the installed library through pkg-config (tests/package/deb_test.sh): loads a robot
// and prints its name and active link length.
#include <iostream>
#include "swz/robot_loader.h"
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const swz::RobotModel m = swz::LoadRobot(argv[1]);
  std::cout << m.name << " l = " << m.active_length_m << "\n";
}
