# lash: the two commands are `make reproduce` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
OUT   ?= out
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
PYTHON ?= /usr/bin/python3

.PHONY: all deps configure build test reproduce bench clean

all: build

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: deps build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

reproduce: deps build
	$(BUILD)/apps/lash/lash reproduce --out $(OUT)

bench: deps build
	cmake --build $(BUILD) -j $(JOBS) --target lash_bench
	$(BUILD)/bench/lash_bench --benchmark_out=$(BUILD)/bench.json --benchmark_out_format=json
	@if [ -f $(BUILD)/python/lash/__init__.py ]; then \
	  PYTHONPATH=$(BUILD)/python $(PYTHON) bench/bench_python.py --bench-json $(BUILD)/bench.json --out $(BUILD)/bench_python.json; \
	fi

clean:
	rm -rf $(BUILD)
