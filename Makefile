# pdlab — the commands a new user runs.
#   make test      the whole test suite, release mode (what CI runs)
#   make bench     the speed benchmark of the paper's scene (one core)
#   make validate  the physics validation at full resolution (several minutes)
#   make figures   the paper's figures (not yet: issue 5)

CARGO ?= cargo

.PHONY: build test bench validate figures clean

build:
	$(CARGO) build --release

test:
	$(CARGO) test --release

bench: build
	RAYON_NUM_THREADS=1 ./target/release/pdlab bench

validate: build
	./target/release/pdlab validate

figures:
	@echo "make figures: the experiment runner and figures are not built yet (issues 4 and 5)" >&2
	@exit 1

clean:
	$(CARGO) clean
