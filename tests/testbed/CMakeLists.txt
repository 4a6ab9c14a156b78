# Scenario loading, scoring and the runner end to end (real Bullet, OSMesa, SPLINTR, SQLite).
splintr_add_test(testbed_tests scenario
  SOURCES scenario_test.cpp runner_test.cpp scenario_events_test.cpp runner_events_test.cpp fidelity_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
target_compile_definitions(testbed_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_tests splintr-sim)
# The scorer's types through JSON and its per-node verdicts.
splintr_add_test(testbed_scorer_tests unit
  SOURCES scorer_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
# `splintr score` (issue 19): TUM trajectories, interpolation and places; the replay and
# scoring of a stored run (a synthetic one, and a short splintr-sim run byte for byte).
splintr_add_test(testbed_trajectory_tests unit
  SOURCES trajectory_test.cpp
  LIBS splintr_scoring)
splintr_add_test(testbed_replay_tests integration
  SOURCES replay_test.cpp
  LIBS splintr_testbed splintr_synthetic nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(testbed_replay_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_replay_tests splintr)
# A report's data made by hand (no run), for the report tests and the browser test.
add_library(testbed_report_fixture_data STATIC report_fixture.cpp)
target_link_libraries(testbed_report_fixture_data PUBLIC splintr_testbed)
add_executable(testbed_report_fixture report_fixture_main.cpp)
target_link_libraries(testbed_report_fixture PRIVATE testbed_report_fixture_data)
# report.html: the page of hand-made data, of a short run and of hand-written run directories.
splintr_add_test(testbed_report_tests integration
  SOURCES report_test.cpp
  LIBS testbed_report_fixture_data nlohmann_json::nlohmann_json)
target_compile_definitions(testbed_report_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_report_tests splintr-sim)
# report.html in headless Chromium through chromedriver (W3C WebDriver), for a short run and
# for the hand-made data: no console errors, one map element per node, a real click on a node
# shows its panel.
find_program(SPLINTR_PYTHON3 python3 REQUIRED)
add_test(NAME testbed_report_browser
  COMMAND ${SPLINTR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
          ${CMAKE_SOURCE_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(testbed_report_browser PROPERTIES LABELS scenario TIMEOUT 600)
# sweep.html in headless Chromium (issue 16): a hand-made finished sweep (testbed_sweep_fixture)
# aggregated by splintr-sim aggregate; every task's dot, PR curve and the threshold plots drawn.
add_executable(testbed_sweep_fixture sweep_fixture.cpp)
target_link_libraries(testbed_sweep_fixture PRIVATE splintr_testbed)
add_test(NAME testbed_sweep_browser
  COMMAND ${SPLINTR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_browser_test.py
          ${CMAKE_SOURCE_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(testbed_sweep_browser PROPERTIES LABELS integration TIMEOUT 300)
# The scenario suite (issue 6): each scenario in scenarios/ runs whole through splintr-sim and
# passes when every expectation in its `expect` section is met (exit 0; 1 lists the failures).
# Goals are reported in the run's summary and report.html, never asserted.
# Each run also writes its export frames (companions and depth, export_frames: true; no score
# changes) for the round trip below.
foreach(scenario boyd_floor1 aliasing_corridor elevator_lobbies kidnapped door_state lighting)
  add_test(NAME scenario:${scenario}
    COMMAND splintr-sim run ${CMAKE_SOURCE_DIR}/scenarios/${scenario}.yaml
            --out ${CMAKE_BINARY_DIR}/scenario_runs/${scenario} --progress-every 20 --set export_frames=true)
  set_tests_properties(scenario:${scenario} PROPERTIES LABELS scenario TIMEOUT 1800
                       ENVIRONMENT OMP_THREAD_LIMIT=1 FIXTURES_SETUP scenario_run_${scenario})
endforeach()
# Hostile scenario input (issue 14): loading only, no run.
splintr_add_test(testbed_scenario_input_tests unit
  SOURCES scenario_input_test.cpp
  LIBS splintr_testbed)
# Sweeps (issue 16): sweep files, expansion, task list, job script, the Slurm backend against
# fake tools, aggregation on hand-made scores.
splintr_add_test(testbed_sweep_tests unit
  SOURCES sweep_test.cpp sweep_aggregate_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
# A real 4-task local sweep of tests/data/sweep/tiny.yaml, SIGKILL and resume, a failing task.
splintr_add_test(testbed_sweep_run_tests integration
  SOURCES sweep_run_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
target_compile_definitions(testbed_sweep_run_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_sweep_run_tests splintr-sim)
# The same sweep through a real single-node Slurm cluster (scripts/slurm-local; root, the
# slurm-wlm and munge packages): every task finished, each score.json equal to the local
# backend's byte for byte, the cluster's daemons gone after stop.
add_test(NAME testbed_sweep_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(testbed_sweep_slurm PROPERTIES LABELS slurm TIMEOUT 900)
# splintr-sim export (issue 19): depth registration on synthetic images; a 3-stop run with
# export_frames and a 2-stop drive exported to tum-rgbd, kitti-poses and vpr; bad input.
splintr_add_test(testbed_export_tests integration
  SOURCES export_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
target_compile_definitions(testbed_export_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_export_tests splintr-sim)
# The TUM export read back by an independent reader (tum_reader_test.py, Python's standard
# library only): the fixture runs data/export_tiny.yaml (2 stops, export_frames) and exports it.
set(SPLINTR_TUM_FIXTURE ${CMAKE_BINARY_DIR}/export_fixture)
add_test(NAME testbed_export_tum_fixture
  COMMAND sh -c "$<TARGET_FILE:splintr-sim> run ${CMAKE_CURRENT_SOURCE_DIR}/data/export_tiny.yaml --out ${SPLINTR_TUM_FIXTURE}/run --quiet >/dev/null && $<TARGET_FILE:splintr-sim> export ${SPLINTR_TUM_FIXTURE}/run --format tum-rgbd --out ${SPLINTR_TUM_FIXTURE}/tum")
set_tests_properties(testbed_export_tum_fixture PROPERTIES LABELS integration TIMEOUT 300
                     FIXTURES_SETUP export_tum ENVIRONMENT OMP_THREAD_LIMIT=1)
add_test(NAME testbed_export_tum_reader
  COMMAND ${SPLINTR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tum_reader_test.py ${SPLINTR_TUM_FIXTURE}/tum)
set_tests_properties(testbed_export_tum_reader PROPERTIES LABELS integration TIMEOUT 120 FIXTURES_REQUIRED export_tum)
# Datasets out and in (issue 19): every shipped scenario's whole run (the suite's, above)
# exported in the TUM RGB-D layout, mapped again with `splintr slam --tum` and scored with
# `splintr score`: the same map and score.json as the run's own.
foreach(scenario boyd_floor1 aliasing_corridor elevator_lobbies kidnapped door_state lighting)
  add_test(NAME export_roundtrip:${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_roundtrip.sh ${CMAKE_SOURCE_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
            ${scenario} 0 ${CMAKE_BINARY_DIR}/export_roundtrip/${scenario} ${CMAKE_BINARY_DIR}/scenario_runs/${scenario})
  set_tests_properties(export_roundtrip:${scenario} PROPERTIES LABELS scenario TIMEOUT 900
                       FIXTURES_REQUIRED scenario_run_${scenario})
endforeach()
