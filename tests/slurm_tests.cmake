# A real single-node Slurm (munged, slurmctld, slurmd under a temporary directory, on ports of its
# own) runs examples/slurm/synvis-array.sbatch as a job array; the shards, merged as docs/guide/command-line.md
# says, must equal the unsharded run. Skips (77) where Slurm or munge is not installed or its
# daemons cannot start. Label gl: the array's tasks render.
add_test(NAME slurm
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/run_slurm_test.sh $<TARGET_FILE:synvis_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm PROPERTIES LABELS "gl;slurm" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
