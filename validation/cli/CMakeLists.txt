# The `walters` command (run / check / help on TOML case files) and the case-file library it
# shares with the validation programs (which read the shipped cases of validation/cases/).
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

set(WALTERS_CASES_DIR "${PROJECT_SOURCE_DIR}/validation/cases") # also a definition of walters_audit_support
find_package(Threads REQUIRED)
add_library(walters_case STATIC case.cpp study.cpp lifting_surfaces.cpp maglev_aero.cpp planform_study.cpp ring_wing_study.cpp towed_study.cpp wake_study.cpp
                                maglev_study.cpp ride_section.cpp output_folder.cpp sweep.cpp run_writer.cpp)
target_include_directories(walters_case PUBLIC .)
target_link_libraries(walters_case PUBLIC walters walters_audit_support tomlplusplus::tomlplusplus Threads::Threads)
target_precompile_headers(walters_case REUSE_FROM walters_audit_support)
walters_set_warnings(walters_case)

add_executable(walters_cli main.cpp)
target_link_libraries(walters_cli PRIVATE walters_case CLI11::CLI11)
target_precompile_headers(walters_cli REUSE_FROM walters_audit_support)
set_target_properties(walters_cli PROPERTIES OUTPUT_NAME walters RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
walters_set_warnings(walters_cli)
install(TARGETS walters_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The key reference of the docs, generated from the schemas.
add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/docs/generated/case-files.md"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/docs/generated"
  COMMAND walters_cli help --markdown-page "${PROJECT_BINARY_DIR}/docs/generated/case-files.md"
  DEPENDS walters_cli VERBATIM)
add_custom_target(walters_case_reference DEPENDS "${PROJECT_BINARY_DIR}/docs/generated/case-files.md")
# docs/ is added after validation/: hook the page into the docs target once it exists.
function(walters_case_reference_for_docs)
  if(TARGET docs)
    add_dependencies(docs walters_case_reference)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL walters_case_reference_for_docs)

# CLI tests (label `cli`): every shipped case through the command, compared with the audit's
# own computed values bit for bit; each class of bad input; the exit statuses.
if(WALTERS_BUILD_TESTS)
  add_executable(walters_cli_compare tests/compare_audit.cpp)
  target_link_libraries(walters_cli_compare PRIVATE nlohmann_json::nlohmann_json)
  walters_set_warnings(walters_cli_compare)
  set(cli_work "${PROJECT_BINARY_DIR}/ctest-cli")
  foreach(study towed planform wake ring_wing maglev)
    set(extra "")
    if(study STREQUAL "maglev") # the audit's suspension frequencies are those of the rigid 6-DOF model
      set(extra --set design.model=rigid)
    endif()
    add_test(NAME cli.case.${study}.run
             COMMAND walters_cli run "${WALTERS_CASES_DIR}/${study}.toml" ${extra} --out "${cli_work}/case-${study}")
    set_tests_properties(cli.case.${study}.run PROPERTIES LABELS cli FIXTURES_SETUP cli_case_${study})
    add_test(NAME cli.case.${study}.matches_audit
             COMMAND walters_cli_compare ${study} "${cli_work}/case-${study}/result.json"
                     "${PROJECT_BINARY_DIR}/ctest-audit/records")
    set_tests_properties(cli.case.${study}.matches_audit PROPERTIES LABELS cli
                         FIXTURES_REQUIRED "cli_case_${study};audit_records")
  endforeach()

  # the lattice of the shipped cases: the same lift arm and slope scale as the audit's
  foreach(study towed maglev)
    add_test(NAME cli.case.${study}.lattice.run
             COMMAND walters_cli run "${WALTERS_CASES_DIR}/${study}.toml" --set aero.model=vortex-lattice --no-figures
                     --out "${cli_work}/case-${study}-lattice")
    set_tests_properties(cli.case.${study}.lattice.run PROPERTIES LABELS cli FIXTURES_SETUP cli_case_${study}_lattice)
    add_test(NAME cli.case.${study}.lattice.matches_audit
             COMMAND walters_cli_compare ${study}_lattice "${cli_work}/case-${study}-lattice/result.json"
                     "${PROJECT_BINARY_DIR}/ctest-audit/records")
    set_tests_properties(cli.case.${study}.lattice.matches_audit PROPERTIES LABELS cli
                         FIXTURES_REQUIRED "cli_case_${study}_lattice;audit_records")
  endforeach()

  # walters_cli_test(NAME STATUS REGEX [BASE case FROM text TO text] [CASE file] [MODE run|check|help|none] [ARGS a|b] [WRITES])
  function(walters_cli_test name status regex)
    cmake_parse_arguments(T "WRITES" "BASE;FROM;TO;CASE;MODE;ARGS" "" ${ARGN})
    set(defs -DWALTERS=$<TARGET_FILE:walters_cli> -DWORK=${cli_work}/${name} -DRC=${status} -DREGEX=${regex})
    foreach(v BASE FROM TO CASE MODE ARGS)
      if(DEFINED T_${v})
        list(APPEND defs "-D${v}=${T_${v}}")
      endif()
    endforeach()
    if(T_WRITES)
      list(APPEND defs -DWRITES=ON)
    endif()
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/expect.cmake")
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  endfunction()

  set(towed "${WALTERS_CASES_DIR}/towed.toml")
  set(planform "${WALTERS_CASES_DIR}/planform.toml")
  # bad input: exit 1, the file, the line, the key, the rule and the value; nothing written
  walters_cli_test(bad.syntax 1 "towed.toml:[0-9]+:[0-9]+: TOML syntax error" BASE ${towed} FROM "[flight]" TO "[flight")
  walters_cli_test(bad.unknown_key 1 "towed.toml:[0-9]+: unknown key 'flight.sped_m_s' for study \"towed\" \\(did you mean 'flight.speed_m_s'\\?\\)"
                   BASE ${towed} FROM "speed_m_s = 100" TO "sped_m_s = 100")
  walters_cli_test(bad.unknown_table 1 "towed.toml:[0-9]+: unknown table \\[fligth\\] for study \"towed\" \\(did you mean \\[flight\\]\\?\\)"
                   BASE ${towed} FROM "[flexible_mode_table]" TO "[fligth]\\n[flexible_mode_table]")
  walters_cli_test(bad.missing_key 1 "towed.toml:[0-9]+: missing required key 'flight.lift_N'"
                   BASE ${towed} FROM "lift_N = 1470" TO "")
  walters_cli_test(bad.wrong_type 1 "towed.toml:[0-9]+: key 'mass.vehicle_kg' must be a number, got a string \"fifty\""
                   BASE ${towed} FROM "vehicle_kg = 50" TO "vehicle_kg = \"fifty\"")
  walters_cli_test(bad.non_finite 1 "towed.toml:[0-9]+: key 'mass.vehicle_kg' must be finite, got inf"
                   BASE ${towed} FROM "vehicle_kg = 50" TO "vehicle_kg = inf")
  walters_cli_test(bad.negative_mass 1 "towed.toml:[0-9]+: key 'mass.vehicle_kg' must be > 0, got -50"
                   BASE ${towed} FROM "vehicle_kg = 50" TO "vehicle_kg = -50")
  walters_cli_test(bad.aft_body_heavier 1 "key 'mass.aft_body_kg' must be < mass.vehicle_kg = 50"
                   BASE ${towed} FROM "aft_body_kg = 25" TO "aft_body_kg = 60")
  walters_cli_test(bad.flap_wider_than_chord 1 "planform.toml:[0-9]+: key 'surfaces.AHS.flap_chord_ft' must be < the tip chord 8.5 ft"
                   BASE ${planform} FROM "mounting = \"full\"" TO "mounting = \"full\"\\nflap_chord_ft = 9")
  walters_cli_test(bad.gap_closes 1 "maglev.toml:[0-9]+: key 'vehicle.nominal_gap_ft' must be > 0, got -0.5"
                   BASE ${WALTERS_CASES_DIR}/maglev.toml FROM "nominal_gap_ft = 0.5" TO "nominal_gap_ft = -0.5")
  walters_cli_test(bad.set_unknown_key 1 "--set spring.k_Nm=1000: unknown key 'spring.k_Nm' .*did you mean 'spring.k_N_m'"
                   CASE ${towed} ARGS "--set|spring.k_Nm=1000")
  walters_cli_test(bad.set_out_of_domain 1 "--set spring.k_N_m=-1: key 'spring.k_N_m' must be > 0, got -1"
                   CASE ${towed} ARGS "--set|spring.k_N_m=1000,-1")
  walters_cli_test(bad.check 1 "must be > 0, got -50" MODE check BASE ${towed} FROM "vehicle_kg = 50" TO "vehicle_kg = -50")
  # usage errors: exit 2
  walters_cli_test(usage.no_command 2 "A subcommand is required|subcommand" MODE none)
  walters_cli_test(usage.no_out 2 "--out is required" MODE none ARGS "run|${towed}")
  walters_cli_test(usage.unknown_option 2 "bogus" MODE check CASE ${towed} ARGS "--bogus")
  walters_cli_test(usage.no_case_file 2 "no case file" CASE ${cli_work}/none.toml)
  walters_cli_test(usage.three_sweeps 2 "at most two --set may list several values" CASE ${towed}
                   ARGS "--set|spring.k_N_m=1000,2000|--set|flight.speed_m_s=90,100|--set|flight.lift_N=1400,1500")
  walters_cli_test(usage.set_twice 2 "key 'spring.k_N_m' is set twice" CASE ${towed}
                   ARGS "--set|spring.k_N_m=1000|--set|spring.k_N_m=2000")
  walters_cli_test(usage.help_unknown_study 2 "no study \"towd\" \\(did you mean \"towed\"\\?\\)" MODE help ARGS towd)
  # numerical failure: exit 3 (surfaces that make no lift: not stabilisable; a Bryson maximum so
  # small that the LQR weight Q overflows)
  set(maglev "${WALTERS_CASES_DIR}/maglev.toml")
  walters_cli_test(numerical.not_stabilisable 3 "numerical failure: Section 3.3.3 CARE: \\(A, B\\) not stabilisable"
                   CASE ${maglev} ARGS "--set|vehicle.lift_slope_per_rad=1e-12")
  # (since issue 11 the Bryson weights themselves reject the overflow: a domain error, exit 1)
  walters_cli_test(numerical.lqr_weight_overflow 1 "Section 3.3.3 Bryson weights: Q = C' diag\\(1/y_max\\^2\\) C must be finite \\(the inputs overflow it\\)"
                   CASE ${towed} ARGS "--set|bryson.u_m_s=1e-200")
  # check validates what run validates (physics domains included), exit 1, nothing written
  walters_cli_test(bad.check_speed_huge 1 "outside the domain" MODE check CASE ${towed} ARGS "--set|flight.speed_m_s=1e200")
  walters_cli_test(numerical.check_speed_tiny 3 "numerical failure: Section 3.3.3 CARE" MODE check CASE ${towed} ARGS "--set|flight.speed_m_s=1e-6")
  walters_cli_test(bad.aft_inertia_above_vehicle 1 "must give B_1 = B_A \\+ m_A c1 c3 < mass.pitch_inertia_kg_m2 = 3.2"
                   MODE check CASE ${towed} ARGS "--set|mass.aft_pitch_inertia_kg_m2=4")
  walters_cli_test(bad.aft_inertia_equal 1 "must give B_1" MODE check CASE ${towed} ARGS "--set|mass.aft_pitch_inertia_kg_m2=3.2")
  walters_cli_test(bad.surface_name 1 "the name must be 1 to 64 letters, digits"
                   MODE check BASE ${planform} FROM "[surfaces.FVS]" TO "[surfaces.\"F|VS\"]")
  walters_cli_test(bad.measured_folder 1 "key 'measured.file' must name an existing file .*not a regular file"
                   MODE check CASE ${WALTERS_CASES_DIR}/ring_wing.toml ARGS "--set|measured.file=\".\"")
  walters_cli_test(bad.points_too_many 1 "key 'gust_response.points' must be in \\[2, 1e\\+05\\], got 1e\\+08"
                   MODE check CASE ${towed} ARGS "--set|gust_response.points=100000000")
  # aero.model and the lattices' panel counts (check validates as run does)
  walters_cli_test(bad.aero_model_name 1 "key 'aero.model' must be one of \"empirical\", \"lifting-line\", \"vortex-lattice\", got \"vortex_lattice\""
                   MODE check CASE ${towed} ARGS "--set|aero.model=vortex_lattice")
  walters_cli_test(bad.ring_round_multiple 1 "key 'aero.ring_lattice.round' must be a multiple of 4 .*got 98"
                   MODE check CASE ${towed} ARGS "--set|aero.ring_lattice.round=98")
  walters_cli_test(bad.ring_panels_too_many 1 "key 'aero.ring_lattice.round' must give chordwise x round <= 2304 panels .*got 24 x 192 = 4608"
                   MODE check CASE ${towed} ARGS "--set|aero.ring_lattice.round=192|--set|aero.ring_lattice.chordwise=24")
  walters_cli_test(bad.vlm_panels 1 "key 'aero.vortex_lattice.chordwise' must be in \\[2, 32\\], got 40"
                   MODE check CASE ${WALTERS_CASES_DIR}/maglev.toml ARGS "--set|aero.vortex_lattice.chordwise=40")
  walters_cli_test(bad.surface_taper 1 "key 'aero.surfaces.FVS.tip_chord_ft' must be <= aero.surfaces.FVS.root_chord_ft = 10.2"
                   MODE check CASE ${WALTERS_CASES_DIR}/maglev.toml ARGS "--set|aero.surfaces.FVS.tip_chord_ft=12")
  walters_cli_test(good.towed_lattice 0 "valid case of study \"towed\"" MODE check CASE ${towed} ARGS "--set|aero.model=vortex-lattice")
  walters_cli_test(good.maglev_lattice 0 "valid case of study \"maglev\"" MODE check CASE ${WALTERS_CASES_DIR}/maglev.toml
                   ARGS "--set|aero.model=vortex-lattice")
  # the disturbance sections: bounded inputs, cross-key rule, check as run
  walters_cli_test(bad.turbulence_negative 1 "key 'turbulence.intensity_m_s' must be in \\[0, 30.48\\], got -1"
                   MODE check CASE ${towed} ARGS "--set|turbulence.intensity_m_s=-1")
  walters_cli_test(bad.roughness_cut_on 1 "maglev.toml:[0-9]+: key 'roughness.cut_on_per_m' must be in .0, 0.1., got 0"
                   MODE check BASE ${WALTERS_CASES_DIR}/maglev.toml FROM "cut_on_per_m = 0.01" TO "cut_on_per_m = 0")
  walters_cli_test(bad.sag_above_span 1 "key 'guideway.sag_ft' must be <= guideway.span_ft / 100 = 0.2 \\(a small deflection of the span\\), got 0.5"
                   MODE check CASE ${WALTERS_CASES_DIR}/maglev.toml ARGS "--set|guideway.span_ft=20|--set|guideway.sag_ft=0.5")
  walters_cli_test(bad.simulation_choice 1 "key 'ride.simulation' must be one of"
                   MODE check CASE ${towed} ARGS "--set|ride.simulation=yes")
  walters_cli_test(bad.tow_arm_removed 1 "unknown key 'mass.tow_arm_c2_m'" MODE check CASE ${towed} ARGS "--set|mass.tow_arm_c2_m=0.1")
  # good runs
  walters_cli_test(good.check 0 "valid case of study \"towed\"" MODE check CASE ${towed})
  walters_cli_test(good.sweep 0 "wrote" CASE ${towed} ARGS "--set|spring.k_N_m=1000,2000,4000" WRITES)
  walters_cli_test(good.help 0 "spring.k_N_m" MODE help ARGS towed)
  walters_cli_test(good.help_sweep_layout 0 "run_values" MODE help)
  walters_cli_test(good.sweep_grid 0 "wrote" CASE ${towed}
                   ARGS "--set|spring.k_N_m=1000,2000,4000|--set|flight.speed_m_s=90,100|--no-figures" WRITES)
  walters_cli_test(good.sweep_parallel 0 "wrote .*12 runs" CASE ${towed}
                   ARGS "--set|spring.k_N_m=1000,1200,1400,1600,1800,2000,2200,2400,2600,2800,3000,3200|--jobs|2" WRITES)

  # a user's files in --out survive every command
  add_test(NAME cli.output.user_files_survive
           COMMAND ${CMAKE_COMMAND} -DWALTERS=$<TARGET_FILE:walters_cli> -DWORK=${cli_work}/user_files_survive
                   -DCASES=${WALTERS_CASES_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/out_safety.cmake")
  set_tests_properties(cli.output.user_files_survive PROPERTIES LABELS cli)
  # metamorphic: the open-loop modes do not depend on the Bryson weights (both studies)
  add_test(NAME cli.modes.towed_weights_do_not_rename
           COMMAND ${CMAKE_COMMAND} -DWALTERS=$<TARGET_FILE:walters_cli> -DWORK=${cli_work}/modes_towed -DCASE=${towed}
                   "-DARGS_A=--set|spring.k_N_m=1500" "-DARGS_B=--set|spring.k_N_m=1500|--set|bryson.delta_rad=0.2|--set|bryson.nu_rad_s=20|--set|bryson.w_m_s=0.01"
                   "-DFIELDS=open_loop_modes|open_loop_poles|open_loop_stable" -DDIFFER=K
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/same_field.cmake")
  add_test(NAME cli.modes.maglev_weights_do_not_rename
           COMMAND ${CMAKE_COMMAND} -DWALTERS=$<TARGET_FILE:walters_cli> -DWORK=${cli_work}/modes_maglev -DCASE=${maglev}
                   "-DARGS_A=--set|bryson.z_ft=0.1" "-DARGS_B=--set|bryson.z_ft=0.01|--set|bryson.delta_rad=0.5"
                   "-DFIELDS=open_loop_modes|open_loop_poles" -DDIFFER=K
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/same_field.cmake")
  set_tests_properties(cli.modes.towed_weights_do_not_rename cli.modes.maglev_weights_do_not_rename PROPERTIES LABELS cli)
  # every key of every study acts
  add_executable(walters_cli_every_key tests/every_key_acts.cpp)
  target_link_libraries(walters_cli_every_key PRIVATE walters_case)
  walters_set_warnings(walters_cli_every_key)
  add_test(NAME cli.every_key_acts COMMAND walters_cli_every_key "${WALTERS_CASES_DIR}" "${cli_work}/every_key")
  set_tests_properties(cli.every_key_acts PROPERTIES LABELS cli)
  # ride quality: result.json's RMS = the library's covariance analysis, the simulation within its
  # sampling error, zero and doubled disturbances (linearity)
  add_executable(walters_cli_ride tests/ride_matches_library.cpp)
  target_link_libraries(walters_cli_ride PRIVATE walters_case)
  walters_set_warnings(walters_cli_ride)
  add_test(NAME cli.ride.matches_library COMMAND walters_cli_ride "${WALTERS_CASES_DIR}")
  set_tests_properties(cli.ride.matches_library PROPERTIES LABELS cli)
endif()

walters_single_threaded_blas_tests()

# Google Benchmark of sweep throughput (tests/benchmarks/cli; built with the other benchmarks).
if(WALTERS_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_cli_sweep "${PROJECT_SOURCE_DIR}/tests/benchmarks/cli/bench_cli_sweep.cpp")
    target_link_libraries(bench_cli_sweep PRIVATE walters_case benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(bench_cli_sweep PRIVATE "WALTERS_BENCH_CASES_DIR=\"${WALTERS_CASES_DIR}\"")
    set_target_properties(bench_cli_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
    walters_set_warnings(bench_cli_sweep)
  endif()
endif()
