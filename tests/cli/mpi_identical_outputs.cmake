# The sampling commands, sweep and the reliability commands (their sampling split over the ranks, each
# getting every block before the sums; rank 0 prints) print the same bytes for 1, 2 and 4 MPI ranks and
# 1 or 2 threads,
# and the same as a plain run without mpirun (docs/scaling.md). Few samples: this checks the
# sharding and the fixed reduction order, not statistics.
# Usage: cmake -DCLI=liftdyn -DMPIEXEC=mpirun -DSPEC=data/uncertainty_example.csv -P mpi_identical_outputs.cmake
set(cases
  "uncertainty --lift GouPitan2 --spec ${SPEC} --samples 140000 --seed 7 --n-required 1.9 --format json"
  "uncertainty --lift GouPitan2 --spec ${SPEC} --samples 3000 --seed 7 --criterion eq18 --format csv"
  "sobol --lift GouPitan2 --spec ${SPEC} --samples 600 --seed 3 --bootstrap 50 --format csv"
  "sweep --lift GouPitan2 --param C --from 5e8 --to 5e9 --steps 7 --format csv"
  "reliability --lift GouPitan2 --spec ${SPEC} --method subset --samples 1000 --seed 3 --n-required 1.85 --format json"
  "reliability --lift GouPitan2 --spec ${SPEC} --method importance --samples 1100 --seed 3 --n-required 1.85 --format json"
  "reliability --lift GouPitan2 --spec ${SPEC} --method monte-carlo --samples 5000 --seed 3 --n-required 1.9 --target-cov 0.2 --format csv"
  "reliability --lift GouPitan2 --spec ${SPEC} --method subset --samples 300 --seed 3 --n-required 1.85 --criterion eigen --format json"
  "reliability-design --lift GouPitan2 --spec ${SPEC} --pf-target 1e-4 --vary a0 --samples 1000 --n-required 1.85 --format json"
  "reliability-design --lift GouPitan2 --spec ${SPEC} --pf-target 1e-4 --vary H,d --cost rope --samples 1000 --n-required 1.85 --format json")
foreach(case IN LISTS cases)
  separate_arguments(args UNIX_COMMAND "${case}")
  execute_process(COMMAND ${CLI} ${args} --threads 2 OUTPUT_VARIABLE reference RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR reference STREQUAL "")
    message(FATAL_ERROR "plain run failed (${rc}): ${case}")
  endif()
  foreach(np 1 2 4)
    foreach(threads 1 2)
      execute_process(COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -np ${np} ${CLI} ${args}
                              --threads ${threads}
                      OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 120)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "mpirun -np ${np} --threads ${threads} failed (${rc}): ${case}")
      endif()
      if(NOT out STREQUAL reference)
        message(FATAL_ERROR "output differs with ${np} ranks and ${threads} threads: ${case}")
      endif()
    endforeach()
  endforeach()
  message(STATUS "identical for 1, 2, 4 ranks x 1, 2 threads: ${case}")
endforeach()

# --output FILE under mpirun: rank 0 writes the same bytes to the file, nothing goes to stdout, and a
# failed write (/dev/full) exits 2 instead of being lost in mpirun's forwarding of stdout.
set(output_case "uncertainty --lift GouPitan2 --spec ${SPEC} --samples 3000 --seed 7 --format csv")
separate_arguments(args UNIX_COMMAND "${output_case}")
execute_process(COMMAND ${CLI} ${args} OUTPUT_VARIABLE reference RESULT_VARIABLE rc)
string(RANDOM LENGTH 8 suffix)
set(file "${CMAKE_CURRENT_BINARY_DIR}/mpi_output_${suffix}.csv")
execute_process(COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${CLI} ${args} --output ${file}
                OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 120)
file(READ "${file}" written)
file(REMOVE "${file}")
if(NOT rc EQUAL 0 OR NOT out STREQUAL "" OR NOT written STREQUAL reference)
  message(FATAL_ERROR "--output under mpirun -np 2: exit ${rc}, ${out} on stdout, or the file differs")
endif()
execute_process(COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${CLI} ${args} --output /dev/full
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--output: cannot write '/dev/full': No space left on device")
  message(FATAL_ERROR "--output /dev/full under mpirun -np 2: exit ${rc}, stderr ${err}")
endif()
message(STATUS "--output under mpirun: the file holds the plain run's bytes; /dev/full exits 2")
