find_package(Catch2 REQUIRED)
include(Catch)

add_executable(sedisph_tests test_main.cpp test_kernels.cpp test_cell_grid.cpp
               test_eos_integrator.cpp test_operators.cpp test_scene_reader.cpp
               test_checkpoint.cpp test_fuzz_regressions.cpp test_rheology.cpp
               test_pair_loops.cpp test_mdbc.cpp test_density_diffusion.cpp test_nonlocal.cpp
               test_atomic_file.cpp test_overburden.cpp test_wall_friction.cpp)
target_link_libraries(sedisph_tests PRIVATE sedisph_io Catch2::Catch2)
# The post reader's fuzz regressions (test_fuzz_regressions.cpp).
target_link_libraries(sedisph_tests PRIVATE sedisph_post)
target_compile_definitions(sedisph_tests PRIVATE SEDISPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(sedisph_tests TEST_PREFIX "unit: ")

add_executable(sedisph_regression test_main.cpp test_regression.cpp)
target_link_libraries(sedisph_regression PRIVATE sedisph_io Catch2::Catch2)
target_compile_definitions(sedisph_regression PRIVATE SEDISPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(sedisph_regression TEST_PREFIX "regression: ")

# End-to-end through the programs: run folders, determinism, bad input, ParaView.
set(SEDISPH_BIN $<TARGET_FILE:sedisph>)
add_test(NAME "cli: run folder, 1 vs 2 threads bitwise identical"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_folder.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_run)
# Its run folder cli_run/r1 is read by the ParaView and sphrun tests: a fixture, so that
# `ctest -R paraview` or `ctest -R python` alone runs it first.
set_tests_properties("cli: run folder, 1 vs 2 threads bitwise identical" PROPERTIES
                     FIXTURES_SETUP cli_run_folder)
add_test(NAME "cli: stopped and resumed runs write the same frames as an uninterrupted one"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_resume)
add_test(NAME "cli: runtime faults exit 1 with a report, valid frames and a checkpoint"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_faults)
add_test(NAME "cli: unwritable or full output folder exits 3 with no partial frame"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_errors.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_write_errors)
add_test(NAME "cli: bad input exits 2 and writes nothing"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)

# ParaView's own Python client opens a run. Debian's python3-paraview conflicts with
# libvtk9-dev, so scripts/install-deps.sh unpacks it under /opt/sedisph (README).
find_program(SEDISPH_PVPYTHON pvpython HINTS /opt/sedisph/python3-paraview/usr/bin)
if(SEDISPH_PVPYTHON)
  get_filename_component(_pvbin ${SEDISPH_PVPYTHON} DIRECTORY)
  add_test(NAME "paraview: pvpython opens run.pvd"
           COMMAND ${SEDISPH_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/pvpython_check.py
                   ${_pvbin}/../lib/python3/dist-packages ${CMAKE_CURRENT_BINARY_DIR}/cli_run/r1)
  set_tests_properties("paraview: pvpython opens run.pvd" PROPERTIES
                       FIXTURES_REQUIRED cli_run_folder)
else()
  add_test(NAME "paraview: pvpython opens run.pvd"
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: pvpython not found; run scripts/install-deps.sh")
  set_tests_properties("paraview: pvpython opens run.pvd" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()

# The study scripts' Python reader of run folders (scripts/sphrun.py) on the same run.
add_test(NAME "python: scripts/sphrun.py reads a run folder as the solver wrote it"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphrun_check.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_run/r1)
set_tests_properties("python: scripts/sphrun.py reads a run folder as the solver wrote it"
                     PROPERTIES FIXTURES_REQUIRED cli_run_folder)

# The submerged landslide's hump measure (scripts/heinrich_results.py humps(), results.md
# and humps.md) on synthetic interfaces whose hump count is known by construction.
add_test(NAME "python: the landslide's hump measure counts the sediment surface's humps, not grains in the water"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/humps_check.py ${CMAKE_SOURCE_DIR})

# `sedisph sweep` on a tiny tank (tests/sweep/): --list-commands, and a real 2-run sweep.
add_test(NAME "sweep: --list-commands prints one runnable command per combination"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_list list)
add_test(NAME "sweep: 2-run sweep writes sweep.csv, sweep.md and pareto.png"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_run run)

# Stability at the extremes (docs/stability.md): one coarse, short run per row.
foreach(_row dx_a8 cfl_0.05 cfl_0.5 cfl_1.0 c0_5x c0_40x still_tank_10k still_tank_100k leaves_domain
        cfl_1.5_rejected dt_floor_fault density_ratio_1.0 density_ratio_1.95 density_ratio_2.5
        density_ratio_3.0 hbp_n_0.2 hbp_n_1.5 hbp_m_1 hbp_m_1000 hbp_eta_max_1e2 hbp_eta_max_1e6
        hbp_eta_max_1e6_dt_floor slope_c0 slope_c0.5 slope_c0.8 slope_c1.02 slope_c1.22
        dt_floor_output_sliver)
  add_test(NAME "stability: ${_row}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability.sh $<TARGET_FILE:sedisph>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stability ${_row})
endforeach()
# The two longest rows (~180 s and ~70 s on one core): a fresh clone has no timing data,
# so without a cost ctest -j2 starts them last and they run alone at the end.
set_tests_properties("stability: slope_c0.8" PROPERTIES COST 180)
set_tests_properties("stability: still_tank_100k" PROPERTIES COST 70)

# sedisph-post compare RUN --case CASE: the comparisons of cases/NAME/expect.toml.
add_test(NAME "cli: compare --case runs a case's expect.toml comparisons"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_case.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_case)

# mDBC walls (boundary.wall_continuity = "wall_line", the default): a sliding block's thin
# edge stays out of the wall (docs/stability.md, "Front beads that sank below the wall line").
add_test(NAME "regression: mDBC walls keep a sliding block's thin edge out of the wall"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/wall_line_continuity.sh
                 $<TARGET_FILE:sedisph> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/wall_line_continuity)
set_tests_properties("regression: mDBC walls keep a sliding block's thin edge out of the wall"
                     PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" TIMEOUT 600)

# The granular collapse with mu(I) and mDBC walls lands in the published run-out band.
add_test(NAME "regression: granular collapse (mu(I), mDBC walls, l0/20): run-out inside the published band"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/granular_band.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/granular_band)
add_test(NAME "regression: granular collapse (nonlocal fluidity, l0/20): run-out inside the published band"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/granular_band.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/granular_band_nonlocal scene_nonlocal.toml)

# A real coarse dam break through every sedisph-post subcommand (and ParaView's client on
# the view.py that `paraview` writes, where pvpython is available).
if(SEDISPH_PVPYTHON)
  set(_pvsite ${_pvbin}/../lib/python3/dist-packages)
else()
  set(_pvsite "")
endif()
add_test(NAME "cli: a real dam break through every sedisph-post subcommand"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/post_all.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_post
                 "${_pvsite}")

# A slide down a slope: the front follows the slope, not a level line.
add_test(NAME "cli: sedisph-post front measures a slide along its slope"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/post_slope.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_slope)

# Resume of a periodic Bingham channel and a granular collapse (rheology, overburden yield,
# moving gate; and with the nonlocal law, whose fluidity is state), stopped by SIGINT or
# extended with --end, byte-identical to one run.
add_test(NAME "cli: resumed periodic and rheology runs write the same frames as an uninterrupted one"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_scenes.sh $<TARGET_FILE:sedisph>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_resume_scenes)

# Lobovsky et al. (2014) dam break, coarse and short: impact time at sensor 1, filtered
# peak size, quasi-static wall pressure; front arrival and water levels at the gauges H1-H4
# (tolerances justified in the script).
add_test(NAME "regression: Lobovsky dam break hits the wall on time, with a wall pressure of the right size, and its front and water levels on time at the gauges"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/lobovsky_impact.sh $<TARGET_FILE:sedisph>
                 $<TARGET_FILE:sedisph-post> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/lobovsky_impact)
set_tests_properties("regression: Lobovsky dam break hits the wall on time, with a wall pressure of the right size, and its front and water levels on time at the gauges"
                     PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" TIMEOUT 600)
