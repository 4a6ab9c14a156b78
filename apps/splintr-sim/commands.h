// Sub-commands of `splintr-sim`. Each Add*Command registers a CLI11 sub-command whose
// callback does the work; errors are thrown (std::exception) and reported once by main.
#pragma once

#include <CLI/CLI.hpp>

// Exit status of a command that ran to its end (run: 1 when an expectation failed).
extern int g_command_status;

void AddBuildWorldCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddDriveCommand(CLI::App& app);  // apps/splintr-sim/cmd_drive.cpp (sim/robot_create)
void AddRunCommand(CLI::App& app);    // apps/splintr-sim/cmd_run.cpp (testbed)
void AddCascadeDataCommand(CLI::App& app);  // apps/splintr-sim/cmd_cascade_data.cpp (sim/datagen)
