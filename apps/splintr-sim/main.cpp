// splintr-sim: build worlds, render views, drive the simulated robot, run scenarios, export
// runs to other tools' formats, print the robot's configuration. Bad input (file, YAML, parameter) is one line and exit 2
// (apps/common/app_main.h); a scenario whose expectations fail exits 1.
#include "app_main.h"
#include "commands.h"
#include "common/process.h"

int g_command_status = 0;

int main(int argc, char** argv) {
  common::TuneAllocator();
  CLI::App app{"splintr-sim: the SPLINTR testbed's simulator (hallway worlds, OSMesa rendering, iRobot Create)"};
  app.require_subcommand(1);
  AddBuildWorldCommand(app);
  AddGenerateWorldCommand(app);
  AddGenerateRouteCommand(app);
  AddRenderCommand(app);
  AddDriveCommand(app);
  AddRunCommand(app);
  AddExportCommand(app);
  AddCascadeDataCommand(app);
  AddConfigCommand(app);
  AddFidelityCommand(app);
  AddPairsCommand(app);
  AddSweepCommand(app);
  AddAggregateCommand(app);
  return apps::RunApp("splintr-sim", app, argc, argv, [] { return g_command_status; });
}
