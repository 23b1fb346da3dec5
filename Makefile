# pdlab — the commands a new user runs.
#   make test      the whole test suite, release mode (what CI runs)
#   make bench     the speed benchmark of the paper's scene (one core)
#   make validate  the physics validation at full resolution (several minutes)
#   make figures   the whole study (experiments/paper.yaml at its default fidelity):
#                  results/paper/ and figures/paper/; cached, so a rerun takes seconds
#   make quick     a small preview study (experiments/quick.yaml): results/quick/, figures/quick/
#   make interop   the published results read by pyarrow, pandas and DuckDB and re-fitted
#                  by scipy, a LAMMPS dump by ASE (tests/interop/; Python 3 and PyPI,
#                  skipped without them)
#   make lint      clippy over every target and rustdoc's link checks, warnings as errors
#                  (needs the clippy component)

CARGO ?= cargo

.PHONY: build test bench validate figures quick interop lint clean

build:
	$(CARGO) build --release

test:
	$(CARGO) test --release

bench: build
	RAYON_NUM_THREADS=1 ./target/release/pdlab bench
	bench/schedule.sh

validate: build
	./target/release/pdlab validate

figures: build
	./target/release/pdlab run experiments/paper.yaml

quick: build
	./target/release/pdlab run experiments/quick.yaml

interop:
	tests/interop/run.sh

lint:
	$(CARGO) clippy --release --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --release --no-deps

clean:
	$(CARGO) clean
