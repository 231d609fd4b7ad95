# Thin driver over CMake. The two commands of the README:
#   make run    install missing packages, build, run the main job on a small default case
#   make test   install missing packages, build, run the whole test suite
BUILD     ?= build
ASAN_BUILD ?= build-asan
PREFIX    ?= /usr/local
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
OUT       ?= out
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test check asan tsan serial mpi fuzz memcheck bench validate symbols install clean format format-check

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DVG_WERROR=ON -DCMAKE_INSTALL_PREFIX=$(PREFIX) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	./$(BUILD)/vibrogas paper --quick --force -o $(OUT)/paper

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

check: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DVG_SANITIZE=ON -DVG_WERROR=ON -DVG_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -LE slow

# The build with distributed sweeps (VG_MPI=ON, Open MPI from Debian) and its MPI tests.
MPI_BUILD ?= build-mpi
mpi:
	VG_EXTRA_PACKAGES="libopenmpi-dev openmpi-bin" scripts/install-deps.sh
	cmake -S . -B $(MPI_BUILD) -DCMAKE_BUILD_TYPE=Release -DVG_MPI=ON -DVG_WERROR=ON -DVG_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(MPI_BUILD) -j $(JOBS)
	cd $(MPI_BUILD) && ctest --output-on-failure -L mpi

# ThreadSanitizer (clang, LLVM OpenMP + Archer) over the tests labelled threads or restart.
tsan: deps
	scripts/tsan.sh build-tsan

# The build without OpenMP (VG_OPENMP=OFF: every parallel loop serial) and its suite,
# which must give the same results (the engines are thread-count independent).
SERIAL_BUILD ?= build-serial
serial: deps
	cmake -S . -B $(SERIAL_BUILD) -DCMAKE_BUILD_TYPE=Release -DVG_OPENMP=OFF -DVG_WERROR=ON -DVG_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(SERIAL_BUILD) -j $(JOBS)
	cd $(SERIAL_BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

# libFuzzer harnesses (clang, ASan + UBSan) for the option/config parser and the
# checkpoint reader, FUZZ_SECONDS each; fails on any crash, leak or sanitizer report.
FUZZ_SECONDS ?= 60
fuzz:
	scripts/fuzz.sh $(FUZZ_SECONDS)

# The fast test suite under valgrind memcheck (on demand): MEMCHECK_TESTS=regex for a subset.
MEMCHECK_BUILD ?= build-memcheck
MEMCHECK_TESTS ?= .
memcheck: deps
	cmake -S . -B $(MEMCHECK_BUILD) -DCMAKE_BUILD_TYPE=Debug -DVG_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(MEMCHECK_BUILD) -j $(JOBS)
	scripts/memcheck.sh $(MEMCHECK_BUILD) '$(MEMCHECK_TESTS)'

bench: build
	@if [ -x bench/run-all.sh ]; then bench/run-all.sh $(BUILD); else echo "no benchmarks yet"; fi

# Long validation runs (minutes each), results go to docs/validation*.md.
validate: build
	@for s in bench/validate/*.sh; do echo "== $$s"; bash $$s $(BUILD) || exit 1; done

# The shared library exports only the vg_ API (style.md section 3).
symbols: deps
	cmake -S . -B build-shared -DVG_SHARED=ON -DVG_BUILD_TESTS=OFF -DVG_BUILD_BENCH=OFF -DVG_WERROR=ON $(CMAKE_FLAGS)
	cmake --build build-shared -j $(JOBS) --target vibrogas
	@bad=$$(nm -D --defined-only build-shared/libvibrogas.so | awk '{print $$3}' | grep -v '^vg_' || true); \
	if [ -n "$$bad" ]; then echo "unprefixed exports:"; echo "$$bad"; exit 1; else echo "symbols: only vg_ exported"; fi

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

format:
	clang-format -i $$(git ls-files '*.c' '*.h')

format-check:
	VG_EXTRA_PACKAGES=clang-format scripts/install-deps.sh
	clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(MEMCHECK_BUILD) $(SERIAL_BUILD) build-fuzz build-shared
