# Every test source is a GoogleTest typed suite instantiated for each backend in the build.
# Common settings for every test program; test_main.cpp adds the GoogleTest main.
add_library(sphfrac_test_main_objects INTERFACE)
target_link_libraries(sphfrac_test_main_objects INTERFACE sphfrac_kernels_headers sphfrac_warnings)
target_include_directories(sphfrac_test_main_objects INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(sphfrac_test_main STATIC test_main.cpp)
target_link_libraries(sphfrac_test_main PUBLIC sphfrac_test_main_objects GTest::gtest)

include(GoogleTest)
function(sphfrac_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sphfrac_test_main ${SPHFRAC_TEST_EXTRA_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                       ENVIRONMENT "OMP_PROC_BIND=false")
endfunction()

file(GLOB _material_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/material/*.cpp)
if(_material_tests)
  sphfrac_add_gtest(test_material ${_material_tests})
  target_link_libraries(test_material PRIVATE sphfrac_eigen)  # the reference eigen-solvers
endif()
file(GLOB _sph_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cpp)
if(_sph_tests)
  sphfrac_add_gtest(test_sph ${_sph_tests})
endif()

# Same case on Serial and on OpenMP with 1 and 2 threads: identical state (1e-12).
add_executable(determinism_probe determinism_probe.cpp)
target_link_libraries(determinism_probe PRIVATE sphfrac_test_main_objects)
set(_det_files "")
foreach(_run IN ITEMS "serial;1" "openmp;1" "openmp;2")
  list(GET _run 0 _backend)
  list(GET _run 1 _threads)
  if(NOT (_backend STREQUAL "openmp" AND NOT Kokkos_ENABLE_OPENMP))
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/determinism_${_backend}_${_threads}.bin)
    add_test(NAME determinism.${_backend}.threads${_threads}
             COMMAND determinism_probe ${_backend} ${_file} --kokkos-threads=${_threads})
    set_tests_properties(determinism.${_backend}.threads${_threads} PROPERTIES
                         FIXTURES_SETUP determinism LABELS unit ENVIRONMENT "OMP_PROC_BIND=false")
    list(APPEND _det_files ${_file})
  endif()
endforeach()
add_test(NAME determinism.compare COMMAND determinism_probe --compare ${_det_files})
set_tests_properties(determinism.compare PROPERTIES FIXTURES_REQUIRED determinism LABELS unit)

# MPI builds: the same case on 1, 2 and 4 processes (MpiDomain: Zoltan RCB, ghosts,
# migration) must give the one-process serial state bit for bit. Four processes share
# this machine's two cores (oversubscribed, one thread each).
if(SPHFRAC_MPI)
  target_link_libraries(determinism_probe PRIVATE sphfrac_mpi)
  set(_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
               OMPI_MCA_btl_vader_single_copy_mechanism=none OMP_PROC_BIND=false OMP_NUM_THREADS=1)
  set(_mpi_files "")
  # "4;--scrambled": every process starts with particles of all boxes, so that nearly all
  # migrate at the first neighbour build. "3;--lopsided": the boxes are cut from the
  # lower-left quarter only, so that the domain re-balances at the first build (the probe
  # fails if not).
  foreach(_run IN ITEMS "1" "2" "4" "4;--scrambled" "3;--lopsided")
    list(GET _run 0 _ranks)
    list(LENGTH _run _words)
    set(_mode "")
    set(_name ranks${_ranks})
    if(_words GREATER 1)
      list(GET _run 1 _mode)
      string(SUBSTRING ${_mode} 2 -1 _start)
      set(_name ranks${_ranks}.${_start})
    endif()
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/determinism_mpi_${_name}.bin)
    add_test(NAME determinism.mpi.${_name}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
                     $<TARGET_FILE:determinism_probe> --mpi serial ${_file} ${_mode} --kokkos-threads=1)
    set_tests_properties(determinism.mpi.${_name} PROPERTIES FIXTURES_SETUP determinism_mpi LABELS "unit;mpi"
                         PROCESSORS ${_ranks} RESOURCE_LOCK mpi TIMEOUT 300 ENVIRONMENT "${_mpi_env}")
    list(APPEND _mpi_files ${_file})
  endforeach()
  # The exchanges with MPI on the (here: host) buffers themselves, as a CUDA-aware MPI
  # runs them (SPHFRAC_MPI_DEVICE_BUFFERS): the same state.
  if(NOT SPHFRAC_MPI_DEVICE_BUFFERS)
    add_executable(determinism_probe_device_buffers determinism_probe.cpp)
    target_link_libraries(determinism_probe_device_buffers PRIVATE sphfrac_test_main_objects sphfrac_mpi)
    target_compile_definitions(determinism_probe_device_buffers PRIVATE SPHFRAC_MPI_DEVICE_BUFFERS)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/determinism_mpi_device_buffers.bin)
    add_test(NAME determinism.mpi.ranks4.scrambled.device_buffers
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 4
                     $<TARGET_FILE:determinism_probe_device_buffers> --mpi serial ${_file} --scrambled --kokkos-threads=1)
    set_tests_properties(determinism.mpi.ranks4.scrambled.device_buffers PROPERTIES FIXTURES_SETUP determinism_mpi
                         LABELS "unit;mpi" PROCESSORS 4 RESOURCE_LOCK mpi TIMEOUT 300 ENVIRONMENT "${_mpi_env}")
    list(APPEND _mpi_files ${_file})
  endif()
  add_test(NAME determinism.mpi.compare
           COMMAND determinism_probe --compare --exact ${CMAKE_CURRENT_BINARY_DIR}/determinism_serial_1.bin ${_mpi_files})
  set_tests_properties(determinism.mpi.compare PROPERTIES FIXTURES_REQUIRED "determinism;determinism_mpi"
                       LABELS "unit;mpi")

  # The driver under mpirun: wong_flaw_45 at 2 mm, the full model to its post-peak stop, on
  # 1, 2 and 4 processes, and restarted across process counts, must write the same history,
  # cracks, summary and HDF5 states.
  set(_mpi_runs "")
  foreach(_ranks IN ITEMS 1 2 4)
    set(_out ${CMAKE_BINARY_DIR}/mpi_runs/wong_flaw_45_np${_ranks})
    add_test(NAME driver.mpi.wong_flaw_45.ranks${_ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
                     $<TARGET_FILE:sphfrac> run ${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml -o ${_out} --force
                     --no-plots --set specimen.particle_spacing_m=2e-3 --kokkos-threads=1)
    set_tests_properties(driver.mpi.wong_flaw_45.ranks${_ranks} PROPERTIES FIXTURES_SETUP mpi_runs LABELS mpi
                         PROCESSORS ${_ranks} RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
    list(APPEND _mpi_runs ${_out})
  endforeach()
  # Three processes re-balancing at every neighbour rebuild where one owns more than the
  # mean (3 148 particles do not split evenly in three): the same outputs, and at least
  # one re-balancing in summary.json.
  set(_out ${CMAKE_BINARY_DIR}/mpi_runs/wong_flaw_45_np3_rebalanced)
  add_test(NAME driver.mpi.wong_flaw_45.ranks3_rebalanced
           COMMAND sh -c "${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 3 \
                   '$<TARGET_FILE:sphfrac>' run '${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml' -o '${_out}' --force \
                   --no-plots --set specimen.particle_spacing_m=2e-3 --set run.rebalance_imbalance=1.0 \
                   --kokkos-threads=1 && grep -E '\"rebalances\": [1-9]' '${_out}/summary.json'")
  set_tests_properties(driver.mpi.wong_flaw_45.ranks3_rebalanced PROPERTIES FIXTURES_SETUP mpi_runs LABELS mpi
                       PROCESSORS 3 RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
  list(APPEND _mpi_runs ${_out})
  # A checkpoint written by 2 processes at step 3000, continued on 4, must end as the
  # uninterrupted runs do.
  set(_restarted ${CMAKE_BINARY_DIR}/mpi_runs/wong_flaw_45_np2_then_np4)
  add_test(NAME driver.mpi.checkpoint_on_2
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 2
                   $<TARGET_FILE:sphfrac> run ${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml -o ${_restarted} --force
                   --no-plots --set specimen.particle_spacing_m=2e-3 --set run.max_steps=3000 --kokkos-threads=1)
  add_test(NAME driver.mpi.restart_on_4
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 4
                   $<TARGET_FILE:sphfrac> run --restart ${_restarted}/checkpoint_00003000.h5 --set run.max_steps=100000
                   --no-plots --kokkos-threads=1)
  set_tests_properties(driver.mpi.checkpoint_on_2 PROPERTIES FIXTURES_SETUP mpi_checkpoint LABELS mpi PROCESSORS 2
                       RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
  set_tests_properties(driver.mpi.restart_on_4 PROPERTIES FIXTURES_REQUIRED mpi_checkpoint FIXTURES_SETUP mpi_runs
                       LABELS mpi PROCESSORS 4 RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
  list(APPEND _mpi_runs ${_restarted})
  add_test(NAME driver.mpi.same_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py ${_mpi_runs})
  set_tests_properties(driver.mpi.same_outputs PROPERTIES FIXTURES_REQUIRED mpi_runs LABELS mpi)
  # Curved jaws on 1 and 3 processes: a jaw particle's grip reads its nearest solid's pair-term
  # row and velocity, which may be a ghost, so the disc's outputs must not depend on the cut.
  # Three, because RCB halves the longest side first: two processes would cut the disc
  # between its jaws, three should also cut one jaw at its axis (brazilian_jaws_40 at 1 mm,
  # 8000 steps, through which the contact arc grows; 5 s on one process).
  set(_jaw_runs "")
  foreach(_ranks IN ITEMS 1 3)
    set(_out ${CMAKE_BINARY_DIR}/mpi_runs/brazilian_jaws_40_np${_ranks})
    add_test(NAME driver.mpi.brazilian_jaws_40.ranks${_ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
                     $<TARGET_FILE:sphfrac> run ${PROJECT_SOURCE_DIR}/cases/brazilian_jaws_40.toml -o ${_out} --force
                     --no-plots --set specimen.particle_spacing_m=1e-3 --set run.max_steps=8000 --kokkos-threads=1)
    set_tests_properties(driver.mpi.brazilian_jaws_40.ranks${_ranks} PROPERTIES FIXTURES_SETUP mpi_jaw_runs LABELS mpi
                         PROCESSORS ${_ranks} RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
    list(APPEND _jaw_runs ${_out})
  endforeach()
  add_test(NAME driver.mpi.brazilian_jaws_40.same_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py ${_jaw_runs})
  set_tests_properties(driver.mpi.brazilian_jaws_40.same_outputs PROPERTIES FIXTURES_REQUIRED mpi_jaw_runs LABELS mpi)
  # The refined case (issue 27) on 1 and 3 processes, 3000 steps: halos of mixed smoothing
  # lengths and of the interfaces' offsets, the same outputs.
  set(_refined_mpi_runs "")
  foreach(_ranks IN ITEMS 1 3)
    set(_out ${CMAKE_BINARY_DIR}/mpi_runs/wong_flaw_45_refined_np${_ranks})
    add_test(NAME driver.mpi.wong_flaw_45_refined.ranks${_ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
                     $<TARGET_FILE:sphfrac> run ${PROJECT_SOURCE_DIR}/cases/wong_flaw_45_refined.toml -o ${_out}
                     --force --no-plots --set run.max_steps=3000 --kokkos-threads=1)
    set_tests_properties(driver.mpi.wong_flaw_45_refined.ranks${_ranks} PROPERTIES FIXTURES_SETUP mpi_refined_runs
                         LABELS mpi PROCESSORS ${_ranks} RESOURCE_LOCK mpi TIMEOUT 600 ENVIRONMENT "${_mpi_env}")
    list(APPEND _refined_mpi_runs ${_out})
  endforeach()
  add_test(NAME driver.mpi.wong_flaw_45_refined.same_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py ${_refined_mpi_runs})
  set_tests_properties(driver.mpi.wong_flaw_45_refined.same_outputs PROPERTIES FIXTURES_REQUIRED mpi_refined_runs
                       LABELS mpi)
  # Work-weighted partition (MpiDomain::WorkWeight): the 0.25 mm tips in 1 mm (ratio 4) on 3
  # processes, 200 steps, weighted and by count: the same outputs, and the weighted boxes
  # balance the step's work (a third the particle pass, by owned particles, two thirds the
  # pair passes, by listed pairs) better than boxes of equal counts.
  set(_weights_out ${CMAKE_BINARY_DIR}/mpi_runs/partition_weights)
  add_test(NAME driver.mpi.work_weighted_partition
           COMMAND sh -c "for w in true false; do ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none \
                   ${MPIEXEC_NUMPROC_FLAG} 3 '$<TARGET_FILE:sphfrac>' run '${PROJECT_SOURCE_DIR}/cases/wong_flaw_45_refined.toml' \
                   -o '${_weights_out}_'$w --force --no-plots --set refinement[0].spacing_ratio=4 --set run.max_steps=200 \
                   --set run.work_weighted_partition=$w --kokkos-threads=1 > /dev/null || exit 1; done; \
                   /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py' '${_weights_out}_true' '${_weights_out}_false' && \
                   /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/driver/partition_balance.py' '${_weights_out}_true' '${_weights_out}_false'")
  set_tests_properties(driver.mpi.work_weighted_partition PROPERTIES LABELS mpi PROCESSORS 3 RESOURCE_LOCK mpi TIMEOUT 300
                       ENVIRONMENT "${_mpi_env}")
  # A numerical fault found by one process of many: every process stops at the same step,
  # one message, a blowup.h5 of the whole state, the same outputs on 1, 2 and 4 processes.
  add_test(NAME driver.mpi.fault_on_one_of_many
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/fault_on_many.py ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:sphfrac> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_BINARY_DIR}/mpi_runs/fault
                   ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py 1 2 4)
  set_tests_properties(driver.mpi.fault_on_one_of_many PROPERTIES LABELS mpi PROCESSORS 4 RESOURCE_LOCK mpi
                       TIMEOUT 300 ENVIRONMENT "${_mpi_env}")
  # SIGKILL of one of two processes: every finished file opens, and the newest checkpoint
  # continues to the uninterrupted run's outputs; SIGTERM to mpirun: both stop at one step
  # with a checkpoint of it, which continues to the same outputs.
  add_test(NAME driver.mpi.signals
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/signals_on_many.py ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:sphfrac> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_BINARY_DIR}/mpi_runs/signals
                   ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py)
  set_tests_properties(driver.mpi.signals PROPERTIES LABELS mpi PROCESSORS 2 RESOURCE_LOCK mpi TIMEOUT 300
                       ENVIRONMENT "${_mpi_env}")
  # A run that stops before any positive stress (2 steps): peak.h5 is the initial state,
  # every id once, at step 0.
  set(_early_out ${CMAKE_BINARY_DIR}/mpi_runs/before_any_peak)
  add_test(NAME driver.mpi.before_any_peak
           COMMAND sh -c "${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 2 \
                   '$<TARGET_FILE:sphfrac>' run '${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml' -o '${_early_out}' \
                   --force --no-plots --set specimen.particle_spacing_m=2e-3 --set run.max_steps=2 \
                   --kokkos-threads=1 && /usr/bin/python3 -c \"import h5py, numpy; f = h5py.File('${_early_out}/peak.h5'); \
                   ids = f['id'][:]; assert (numpy.sort(ids) == numpy.arange(len(ids))).all() and len(ids) == 3148, ids; \
                   assert int(f['step'][()]) == 0; print('peak.h5: ids 0 ..', len(ids) - 1, 'at step 0')\"")
  set_tests_properties(driver.mpi.before_any_peak PROPERTIES LABELS mpi PROCESSORS 2 RESOURCE_LOCK mpi TIMEOUT 120
                       ENVIRONMENT "${_mpi_env}")
  # Bad input on two processes: exit code 2, one message, no output folder.
  set(_bad_out ${CMAKE_BINARY_DIR}/mpi_runs/bad_input)
  add_test(NAME driver.mpi.bad_input
           COMMAND sh -c "rm -rf '${_bad_out}'; ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 2 \
                   '$<TARGET_FILE:sphfrac>' run '${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml' -o '${_bad_out}' \
                   --set specimen.particle_spacing_m=-1 --kokkos-threads=1 > '${_bad_out}.log' 2>&1; code=$?; \
                   cat '${_bad_out}.log'; test $code -eq 2 && test ! -e '${_bad_out}' && \
                   test $(grep -c 'specimen.particle_spacing_m = -1' '${_bad_out}.log') -eq 1")
  set_tests_properties(driver.mpi.bad_input PROPERTIES LABELS mpi PROCESSORS 2 RESOURCE_LOCK mpi TIMEOUT 120
                       ENVIRONMENT "${_mpi_env}")
endif()

# Case-file reader tests: no Kokkos, plain GoogleTest main.
add_executable(test_driver ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_case_config.cpp
                           ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_case_fuzz_regressions.cpp)
target_link_libraries(test_driver PRIVATE sphfrac_case GTest::gtest_main sphfrac_warnings)
target_include_directories(test_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_driver PRIVATE SPHFRAC_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(test_driver DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The criteria asserted at 2 mm and at 1 mm alike (each level adds its own).
set(_gypsum_asserted
    --assert check2_apparent_modulus
    --assert check9_intact_peak_between_yield_and_limit
    --assert check9_intact_fails_with_a_drop
    --assert check10a_beta30_first_tensile_crack_at_a_tip
    --assert check10a_beta45_first_tensile_crack_at_a_tip
    --assert check10b_beta30_both_tips_point_symmetric
    --assert check10b_beta45_both_tips_point_symmetric
    --assert check10e_beta30_wings_before_shear_and_peak
    --assert check10e_beta45_wings_before_shear_and_peak)
# beta = 60 deg's tip cracks at 2 mm only: at 1 mm and the shipped speed the first tensile crack
# starts 38.6 mm from a tip (its tips crack later, at 19.2 MPa, still before the peak).
set(_beta60_tips_asserted
    --assert check10a_beta60_first_tensile_crack_at_a_tip
    --assert check10b_beta60_both_tips_point_symmetric
    --assert check10e_beta60_wings_before_shear_and_peak)

# Validation against the gypsum experiments (physics.md checks 2, 9, 10 revised) at a coarse CI
# resolution, at the shipped quasi-static platen speed (0.0625 m/s). The criteria asserted here
# pass; tests/validation/REPORT.md lists all of them, failures included. The kinks need 1 mm
# at least: on the 2 mm lattice beta = 30 deg's come out at 105 / 60 deg (seed 1) and beta = 45
# deg's wings stay under 4 particles at one tip, so check10c_beta30 is asserted at 1 mm only
# (60 / 60 deg there); beta = 45 deg's is reported: at 1 mm one tip's first crack of 4 particles
# runs along the flaw face (76.7 deg at the other tip).
add_test(NAME validation.gypsum_single_flaw
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation --jobs 2
                 ${_gypsum_asserted} ${_beta60_tips_asserted}
                 --assert check9_intact_peak_vs_experiment --assert check9_half_platen_speed_moves_peak_below_5pct
                 --betas 30 45 60)
set_tests_properties(validation.gypsum_single_flaw PROPERTIES LABELS validation TIMEOUT 2700
                     FIXTURES_SETUP gypsum_2mm ENVIRONMENT "OMP_PROC_BIND=false")

# Check 14 from 2 to 1 mm (issue 25): the beta = 30, 45, 60 deg specimens and the intact one at
# 1 mm, seed 1, at the shipped speed (the criteria that pass at 1 mm asserted there too, with
# beta = 30 deg's kink). Asserted: the peaks of the intact, beta = 30, 45 and 60 deg specimens
# move < 5 % (+1.1, -2.8, -1.4, +4.3 % with the nonlocal onset). Reported: the first tip cracks'
# stress (-28, -14, +22 %) and the kinks (tests/validation/results/resolution_independence.md).
# The half-speed intact run (check 9's rate criterion, the longest run here: about 680 s of
# 760 s) is asserted at 2 mm above; REPORT.md has it at 2 and 1 mm.
add_test(NAME validation.gypsum_1mm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation_1mm --jobs 2
                 --spacing 1e-3 --seeds 1 --betas 30 45 60 --no-half-speed
                 ${_gypsum_asserted} --assert check10c_beta30_kink_angle)
set_tests_properties(validation.gypsum_1mm PROPERTIES LABELS validation TIMEOUT 2700
                     FIXTURES_SETUP gypsum_1mm ENVIRONMENT "OMP_PROC_BIND=false")
add_test(NAME validation.convergence_2mm_to_1mm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/spacing_convergence.py
                 ${CMAKE_BINARY_DIR}/validation ${CMAKE_BINARY_DIR}/validation_1mm --assert intact:peak
                 --assert beta30_seed1:peak --assert beta45_seed1:peak --assert beta60_seed1:peak
                 --json ${CMAKE_BINARY_DIR}/validation_1mm/convergence_2mm_to_1mm.json)
set_tests_properties(validation.convergence_2mm_to_1mm PROPERTIES LABELS validation TIMEOUT 120
                     FIXTURES_REQUIRED "gypsum_2mm;gypsum_1mm")

# The beta = 0 and 90 deg controls need 1 mm: at 2 mm their 1.3 mm aperture lies between
# lattice rows and the solver refuses the flaw. One seed, no intact run (the 90 deg peak
# control needs the intact peak at the same spacing: REPORT.md's 1 mm level). This test, the
# two-flaw cases and the 3-D prism judge where cracks start and link, not strengths, and run
# at 0.25 m/s, 4x the shipped quasi-static speed, to fit CI's budget (REPORT.md has them at the
# shipped speed).
add_test(NAME validation.controls_1mm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation_controls --jobs 2
                 --spacing 1e-3 --seeds 1 --betas 0 90 --no-intact --platen-speed 0.25
                 --assert check10_control_beta0_first_damage_mid_flaw
                 --assert check10_control_beta90_tip_cracks_along_the_flaw)
set_tests_properties(validation.controls_1mm PROPERTIES LABELS validation TIMEOUT 1800
                     ENVIRONMENT "OMP_PROC_BIND=false")

# Brazilian discs (check 12 as revised 2026-12-23: the flattened discs, judged, at their own
# 0.5 mm; the discs between curved jaws and the plain ones are in REPORT.md, not run here) and
# two-flaw coalescence (check 13, at 2 mm, three seeds, 0.25 m/s); the criteria asserted here
# pass, REPORT.md lists all of them. The 40 mm disc passes check 12 but for sigma_t: its first
# tension-driven record at 0.20 R, its main crack (the tension-driven records of the central
# half) at 1.4 deg and 0.04 R, before any crushing; reported, not asserted: sigma_t /
# sigma_t(V) = 1.56 (40 mm) and 1.58 (54 mm) against check 12's 1.5 (Gray's artificial
# stress is off, 2026-12-23), the 54 mm disc's first tension-driven record at 0.87 R and (since
# the nonlocal onset, whose broad crushing zone softens at kappa^p = 0.01 where the band-slip
# rule gave 0.02 at 0.5 mm) its crushing at 5.65 ms, 0.15 ms before its centre cracks
# (tests/validation/results/resolution_independence.md section 8).
add_test(NAME validation.discs_and_two_flaws
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation_groups --jobs 2
                 --groups brazilian two_flaw --disc-loadings flattened --platen-speed 0.25
                 --assert check12_brazilian_flattened_40_first_tensile_damage_near_centre
                 --assert check12_brazilian_flattened_40_main_crack_along_loaded_diameter
                 --assert check12_brazilian_flattened_40_crushing_after_central_crack
                 --assert check12_size_effect_larger_disc_weaker
                 --assert check13_wong_two_flaw_2a_30_90_inner_tips_coalesce_by_peak)
set_tests_properties(validation.discs_and_two_flaws PROPERTIES LABELS validation TIMEOUT 1800
                     ENVIRONMENT "OMP_PROC_BIND=false")

# 3-D (issue 14): the beta = 45 deg prism at 2 mm, 4 layers thick; the criteria asserted here
# pass, the others are reported (the full-model Brazilian cylinder, 10 layers, is too long for
# CI: tests/validation/REPORT_3D.md).
add_test(NAME validation.prism_3d
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation_3d
                 --groups prism_3d --platen-speed 0.25
                 --assert check10a_3d_beta45_tensile_cracks_start_at_both_tips)
set_tests_properties(validation.prism_3d PROPERTIES LABELS validation TIMEOUT 1800
                     ENVIRONMENT "OMP_PROC_BIND=false")

# The 3-D Brazilian cylinder at the case's 1 mm, 4 layers long (about 3 minutes on 2 cores):
# the full DP+GK model splits a flattened cylinder (2 alpha = 30 deg asked) along its loaded
# diametral plane (1.4 deg, 0.0005 R, every layer), and the elastic + Grady-Kipp control splits
# the round one. The full model on the round cylinder crushes under its flat platens first
# (REPORT_3D.md), so it is not run here.
add_test(NAME validation.cylinder_3d_split
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/validate.py
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation_cylinder_3d --jobs 2
                 --groups cylinder_3d --cylinder-thickness 4e-3 --cylinder-variants elastic_gk flattened
                 --assert check12_3d_brazilian_cylinder_elastic_gk_cracks_along_loaded_diametral_plane
                 --assert check12_3d_brazilian_cylinder_flattened_cracks_along_loaded_diametral_plane)
set_tests_properties(validation.cylinder_3d_split PROPERTIES LABELS validation TIMEOUT 1800
                     ENVIRONMENT "OMP_PROC_BIND=false")

# The flattened Brazilian disc (physics.md R50): an elastic disc's statics (the mid-plane carries
# the platen force, no net horizontal force across the vertical mid-line), Wang's k(alpha) against
# Hondros and against finite elements under a uniform pressure on the flats, within 3 %, and the
# centre stress against finite elements under the same rigid frictionless platens, within 8 %
# (-6.5 % and -4.2 % measured at 0.5 mm, -2.4 to -3.4 % at 0.25 mm), at the lattice's 25.7 deg (D = 40 mm)
# and 31.3 deg (D = 54 mm) flats at 0.5 mm (tests/verification/results/flattened_disc.md).
add_test(NAME verification.flattened_disc_40
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verification/flattened_disc.py --angles 30
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/verification/flattened_disc_40)
add_test(NAME verification.flattened_disc_54
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verification/flattened_disc.py --angles 31
                 --diameter 0.054 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/verification/flattened_disc_54)
set_tests_properties(verification.flattened_disc_40 verification.flattened_disc_54 PROPERTIES LABELS validation
                     TIMEOUT 600 ENVIRONMENT "OMP_PROC_BIND=false")

# The refined shipped case (issue 27) on Serial, on OpenMP with 1 and with 2 threads, 3000
# steps: the same outputs bit for bit (mixed smoothing lengths, the interfaces' offsets and
# their corrected velocity gradient included).
set(_refined_runs "")
foreach(_variant IN ITEMS "serial;1" "openmp;1" "openmp;2")
  list(GET _variant 0 _backend)
  list(GET _variant 1 _threads)
  set(_out ${CMAKE_BINARY_DIR}/refined_runs/${_backend}_${_threads})
  add_test(NAME driver.refined.${_backend}_${_threads}
           COMMAND $<TARGET_FILE:sphfrac> run ${PROJECT_SOURCE_DIR}/cases/wong_flaw_45_refined.toml -o ${_out} --force
                   --no-plots --set run.max_steps=3000 --backend ${_backend} --kokkos-threads=${_threads})
  set_tests_properties(driver.refined.${_backend}_${_threads} PROPERTIES FIXTURES_SETUP refined_runs LABELS unit
                       TIMEOUT 600 ENVIRONMENT "OMP_PROC_BIND=false")
  list(APPEND _refined_runs ${_out})
endforeach()
add_test(NAME driver.refined.same_outputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/same_outputs.py ${_refined_runs})
set_tests_properties(driver.refined.same_outputs PROPERTIES FIXTURES_REQUIRED refined_runs LABELS unit)

# Local refinement under load (issue 27, docs/refinement.md): an elastic prism with a zone 4
# times finer stays as uniform as the uniform lattice (tests/verification/results/refined_block.json).
add_test(NAME verification.refined_block
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verification/refined_block.py --no-plain --strain 2e-4
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/verification/refined_block)
set_tests_properties(verification.refined_block PROPERTIES LABELS validation
                     TIMEOUT 600 ENVIRONMENT "OMP_PROC_BIND=false")

# The notched three-point-bending beam (physics.md check 16) at 2 mm: the crack starts at the
# notch tip and runs up the ligament, the beam softens, G_F and K_Ic as recomputed from
# history.csv; the elastic beam's deflection and crack-mouth compliances against the
# continuum's (tests/validation/results/three_point_bending.json: three spacings).
add_test(NAME validation.three_point_bending_2mm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/three_point_bending.py --jobs 2
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/validation/three_point_bending)
set_tests_properties(validation.three_point_bending_2mm PROPERTIES LABELS validation
                     TIMEOUT 600 ENVIRONMENT "OMP_PROC_BIND=false")

# Elastic hoop stress around an open flaw against Kirsch / Inglis (physics.md check 11):
# the quick resolutions only (circle at 1 and 0.5 mm, the beta = 90 ellipse at 1.3 mm).
# tests/verification/results/ holds the full run at three spacings, failures included.
add_test(NAME verification.hole_stress
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verification/hole_stress.py --quick
                 --sphfrac $<TARGET_FILE:sphfrac> --out ${CMAKE_BINARY_DIR}/verification/hole_stress)
set_tests_properties(verification.hole_stress PROPERTIES LABELS validation TIMEOUT 900
                     ENVIRONMENT "OMP_PROC_BIND=false")

# The command line end to end: exit codes, nothing written on bad input, signals.
add_test(NAME driver.command_line
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_cli.py $<TARGET_FILE:sphfrac>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/cli $<TARGET_FILE:sphfrac-bench>)
set_tests_properties(driver.command_line PROPERTIES LABELS unit TIMEOUT 300 COST 200 ENVIRONMENT "OMP_PROC_BIND=false")

# Checkpoint and restart: exact continuation, SIGTERM, SIGKILL at random moments.
set(_restart_backends serial)
if(Kokkos_ENABLE_OPENMP)
  list(APPEND _restart_backends openmp)
endif()
# Under the sanitizers a step is ~50 times slower: a third of the steps, to a similar load (the
# script scales the platen speed), about 4 minutes on 2 cores instead of 18.
set(_restart_length)
if(SPHFRAC_SANITIZE)
  set(_restart_length --steps 400)
endif()
add_test(NAME driver.restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_restart.py $<TARGET_FILE:sphfrac>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/restart ${_restart_length} ${_restart_backends})
# COST: ctest -j starts the longest tests first, so they do not run alone at the end.
set_tests_properties(driver.restart PROPERTIES LABELS unit TIMEOUT 1800 COST 1000 ENVIRONMENT "OMP_PROC_BIND=false")

# The driver's specimen builder and crack analysis (host code on Kokkos host particles).
file(GLOB _driver_parts_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/driver/parts/*.cpp)
sphfrac_add_gtest(test_driver_parts ${_driver_parts_tests})
target_link_libraries(test_driver_parts PRIVATE sphfrac_driver_parts)
target_compile_definitions(test_driver_parts PRIVATE SPHFRAC_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

# The snapshots through a third-party XDMF reader (meshio) against the HDF5 datasets.
add_test(NAME driver.xdmf_readers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_xdmf_readers.py $<TARGET_FILE:sphfrac>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/xdmf_readers 2d)
set_tests_properties(driver.xdmf_readers PROPERTIES LABELS unit TIMEOUT 900 COST 200 ENVIRONMENT "OMP_PROC_BIND=false")
# The 3-D prism's snapshots (1200 steps of 11 000 particles: too long for the sanitiser build).
add_test(NAME driver.xdmf_readers_3d
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/driver/test_xdmf_readers.py $<TARGET_FILE:sphfrac>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/xdmf_readers_3d 3d)
set_tests_properties(driver.xdmf_readers_3d PROPERTIES LABELS validation TIMEOUT 900
                     ENVIRONMENT "OMP_PROC_BIND=false")
