# The testbed: scenarios, the runner (sim -> SPLINTR -> map), ground-truth scoring and the
# report. It sits above sim/ and splintr/ and joins them.
add_library(splintr_testbed src/scenario.cpp src/runner.cpp src/drivers.cpp src/events.cpp src/pipeline.cpp
                            src/scorer.cpp src/report.cpp src/contact_sheet.cpp src/fidelity.cpp
                            src/sweep.cpp src/sweep_backends.cpp src/sweep_aggregate.cpp src/export.cpp)
target_include_directories(splintr_testbed PUBLIC include PRIVATE src)
target_link_libraries(splintr_testbed PUBLIC splintr_slam sim_config sim_render sim_robot_create sim_world
                      nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE yaml-cpp)
# The report's page template (report.cpp injects the run's data into it), compiled in.
include(EmbedFiles)
splintr_embed_files(TARGET splintr_testbed NAMESPACE testbed::internal HEADER report_template.h
                    FILES report/report.html report/report.css report/report.js)
