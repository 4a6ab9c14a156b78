// Sub-commands of `splintr-sim`. Each Add*Command registers a CLI11 sub-command whose
// callback does the work; bad input is thrown as common::InputError and reported once by
// main (one line, exit 2).
#pragma once

#include <CLI/CLI.hpp>

// Exit status of a command that ran to its end (run: 1 when an expectation failed).
extern int g_command_status;

void AddBuildWorldCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddDriveCommand(CLI::App& app);  // apps/splintr-sim/cmd_drive.cpp (sim/robot_create)
void AddRunCommand(CLI::App& app);    // apps/splintr-sim/cmd_run.cpp (testbed)
void AddCascadeDataCommand(CLI::App& app);  // apps/splintr-sim/cmd_cascade_data.cpp (testbed/datagen)
void AddConfigCommand(CLI::App& app);  // apps/splintr-sim/cmd_config.cpp (sim/config)
void AddFidelityCommand(CLI::App& app);  // apps/splintr-sim/cmd_fidelity.cpp (testbed)
void AddPairsCommand(CLI::App& app);     // apps/splintr-sim/cmd_pairs.cpp (testbed)
void AddGenerateWorldCommand(CLI::App& app);  // apps/splintr-sim/cmd_generate.cpp (sim/world)
void AddGenerateRouteCommand(CLI::App& app);  // apps/splintr-sim/cmd_generate.cpp (sim/robot_create)
void AddSweepCommand(CLI::App& app);     // apps/splintr-sim/cmd_sweep.cpp (testbed sweeps)
void AddAggregateCommand(CLI::App& app); // apps/splintr-sim/cmd_sweep.cpp (testbed sweeps)
void AddExportCommand(CLI::App& app);    // apps/splintr-sim/cmd_export.cpp (testbed export)
