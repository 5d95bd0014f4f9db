#!/bin/sh
# expect_passed.sh MODE COMMAND...: runs COMMAND (an mpirun of mpi_work_queue_test MODE), shows
# its output, and passes only when it exits 0 AND rank 0 printed "passed MODE": a crash after the
# verdict line, or a job that ends 0 without one, fails the entry.
mode=$1
shift
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
if [ "$status" -ne 0 ]; then
  echo "expect_passed: exit status $status, expected 0"
  exit 1
fi
if ! printf '%s\n' "$out" | grep -qx "passed $mode"; then
  echo "expect_passed: no line 'passed $mode'"
  exit 1
fi
