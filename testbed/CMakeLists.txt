# The testbed: scenarios, the runner (sim -> SPLINTR -> map), ground-truth scoring and the
# report. It sits above sim/ and splintr/ and joins them.

# The sim-free part (splintr_scoring): the scorer and its options, the SLAM pipelines
# (retrieval, SLAM step, image-level protocol, results), the replay and scoring of a stored run
# against a trajectory (`splintr score`), and the report page. `splintr` (apps/splintr) links
# it, so it never links or includes sim/ (tests/layering_test.py checks the includes).
add_library(splintr_scoring src/score_options.cpp src/scorer.cpp src/pipeline.cpp src/report.cpp
                            src/trajectory.cpp src/replay.cpp)
target_include_directories(splintr_scoring PUBLIC include PRIVATE src)
target_link_libraries(splintr_scoring PUBLIC splintr_slam nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                      PRIVATE yaml-cpp)
# The report's page template (report.cpp injects the run's data into it), compiled in.
include(EmbedFiles)
splintr_embed_files(TARGET splintr_scoring NAMESPACE testbed::internal HEADER report_template.h
                    FILES report/report.html report/report.css report/report.js)

add_library(splintr_testbed src/scenario.cpp src/runner.cpp src/drivers.cpp src/events.cpp src/report_world.cpp
                            src/contact_sheet.cpp src/fidelity.cpp
                            src/sweep.cpp src/sweep_backends.cpp src/sweep_aggregate.cpp src/export.cpp)
target_include_directories(splintr_testbed PUBLIC include PRIVATE src)
target_link_libraries(splintr_testbed PUBLIC splintr_scoring splintr_slam sim_config sim_render sim_robot_create
                      sim_world nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE yaml-cpp)
