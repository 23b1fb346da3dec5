#!/usr/bin/env bash
# LAMMPS on the benchmark's shaker scene, for comparison with `make bench`.
# Needs Debian's lammps package (apt-get install lammps); not part of CI.
# The bed is the one `pdlab bench` deposits (written as a LAMMPS data file).
# Both inputs warm up for 1 s, then time three drive periods at 15 Hz (761905
# steps each), as `pdlab bench` does: read the last three "Loop time" lines
# of each log (seconds per period).
# The LAMMPS contact model is Hertz with LAMMPS's default damping and no-history
# friction: close to, not the same as, the paper's law; it times the same work.
set -euo pipefail
cd "$(dirname "$0")"
../../target/release/pdlab bench --quick --lammps-data bed.data > /dev/null
for f in shaker-lean shaker-gather; do
  lmp -in "$f.in" -log "$f.log" > /dev/null
  echo "$f: $(grep 'Loop time' "$f.log" | tail -3 | awk '{printf "%.2f us/step  ", $4 / 761905 * 1e6}')"
done
