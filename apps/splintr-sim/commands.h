// Sub-commands of `splintr-sim`. Each Add*Command registers a CLI11 sub-command whose
// callback does the work; errors are thrown (std::exception) and reported once by main.
#pragma once

#include <CLI/CLI.hpp>

void AddBuildWorldCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddDriveCommand(CLI::App& app);  // apps/splintr-sim/cmd_drive.cpp (sim/robot_create)
void AddRunCommand(CLI::App& app);    // apps/splintr-sim/cmd_run.cpp (testbed)
