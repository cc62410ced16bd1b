# Unit tests (cmocka), MPI tests at 1 and 2 ranks (label mpi), physics and
# bad-input tests that run the executable.
find_program(MPS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(MPS_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Open MPI refuses root without these (CI runs as root); harmless otherwise.
set(MPS_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

function(mps_unit name)
  add_executable(${name} unit/${name}.c)
  target_link_libraries(${name} PRIVATE mpscore PkgConfig::CMOCKA)
  target_compile_definitions(${name} PRIVATE MPS_TEST_DATA="${MPS_DATA}")
endfunction()

# The same test at 1 and 2 ranks.
function(mps_mpi_test name)
  foreach(np 1 2)
    add_test(NAME ${name}_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}_np${np} PROPERTIES LABELS "mpi" PROCESSORS ${np} ENVIRONMENT "${MPS_MPI_ENV}")
  endforeach()
endfunction()

foreach(t test_operators test_neighbours test_scene test_boundary test_geometry test_heap)
  mps_unit(${t})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS "unit")
endforeach()
foreach(t test_decomp test_halo test_ppe test_rigid test_probes)
  mps_unit(${t})
  mps_mpi_test(${t})
endforeach()

# Physics against references (Python with numpy and h5py).
set(MPS_PHYS ${CMAKE_CURRENT_SOURCE_DIR}/physics)
set(MPS_ENV "${MPS_MPI_ENV};MPS_EXE=$<TARGET_FILE:mpsfloat>;MPS_MPIEXEC=${MPIEXEC_EXECUTABLE};MPS_ROOT=${CMAKE_SOURCE_DIR};MPS_PYTHON=${MPS_PYTHON}")
foreach(t hydrostatic pressure_numerics dam_break ranks_agree dam_break_3d stop_diagnosis body_ranks floating_box moving_walls restart plot time_step contact improved_mps body_3d scenes naito_hydrostatics mpiio_lock ppe_floor)
  add_test(NAME physics_${t} COMMAND ${MPS_PYTHON} ${MPS_PHYS}/test_${t}.py)
  set_tests_properties(physics_${t} PROPERTIES ENVIRONMENT "${MPS_ENV}" LABELS "physics;mpi" PROCESSORS 2)
endforeach()
# The study scripts' analysis on closed-form data (no solver run).
add_test(NAME physics_wave_analysis COMMAND ${MPS_PYTHON} ${MPS_PHYS}/test_wave_analysis.py)
set_tests_properties(physics_wave_analysis PROPERTIES ENVIRONMENT "${MPS_ENV}" LABELS "physics")
add_test(NAME physics_reference_data COMMAND ${MPS_PYTHON} ${MPS_PHYS}/test_reference_data.py)
set_tests_properties(physics_reference_data PROPERTIES ENVIRONMENT "${MPS_ENV}" LABELS "physics")

# The quick subset of the stress suite (scripts/stress runs all of it).
add_test(NAME stress_quick COMMAND ${MPS_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/stress.py --quick --workdir ${CMAKE_CURRENT_BINARY_DIR}/stress_quick)
set_tests_properties(stress_quick PROPERTIES ENVIRONMENT "${MPS_MPI_ENV};MPS_ROOT=${CMAKE_SOURCE_DIR};MPS_BUILD=${CMAKE_BINARY_DIR}" LABELS "physics;mpi" PROCESSORS 2 TIMEOUT 900)

# Bad input: one test per kind, each names the file, key and reason.
file(GLOB MPS_BAD_CASES ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*.case)
foreach(c ${MPS_BAD_CASES})
  get_filename_component(n ${c} NAME_WE)
  add_test(NAME bad_input_${n} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_case.sh ${c})
  set_tests_properties(bad_input_${n} PROPERTIES ENVIRONMENT "${MPS_ENV}" LABELS "input")
endforeach()
set_tests_properties(bad_input_bad_input_two_ranks PROPERTIES PROCESSORS 2)

# The fuzz corpus (tests/fuzz/: odd and malformed scenes found or written by
# hand) under an AddressSanitizer + UBSan build of its own: no input may crash
# or hang the program. scripts/fuzz SECONDS fuzzes further.
add_test(NAME fuzz_corpus_asan COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz --corpus-only)
set_tests_properties(fuzz_corpus_asan PROPERTIES ENVIRONMENT "${MPS_MPI_ENV};MPS_NO_SETUP=1" LABELS "input" TIMEOUT 900)
