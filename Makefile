# The two front doors. Both install missing Debian packages, build Release,
# then run the demo or the whole test suite.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: demo test test-sanitize fuzz bench build deps deps-test deps-bench clean

# Ninja where it is installed (install-deps installs it; "=" so that it is
# looked for after the deps ran, on a fresh machine too); a build folder made
# by another generator is reconfigured from scratch (its objects are rebuilt)
GENERATOR = $(if $(shell command -v ninja 2>/dev/null),Ninja,Unix Makefiles)
define configure
	@if [ -f $(1)/CMakeCache.txt ] && ! grep -q "CMAKE_GENERATOR:INTERNAL=$(GENERATOR)$$" $(1)/CMakeCache.txt; then \
	  rm -rf $(1)/CMakeCache.txt $(1)/CMakeFiles; fi
	@cmake -S . -B $(1) -G "$(GENERATOR)" $(2) >/dev/null
endef

deps:
	@bash scripts/install-deps.sh

deps-test:
	@bash scripts/install-deps.sh --test

deps-bench:
	@bash scripts/install-deps.sh --bench

# what the demo runs: the library, the eom program and the Python module
build: deps
	$(call configure,$(BUILD),-DCMAKE_BUILD_TYPE=Release -DEOM_BUILD_TESTS=OFF -DEOM_BUILD_BENCH=OFF -DEOM_BUILD_PYTHON=ON)
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@echo
	@echo "== eom eval: the three-link biped of seed 000 at its configuration (i) =="
	@$(BUILD)/eom eval examples/three_link.yaml \
	  --q "0.5 sqrt(3)/2 150deg 120deg 30deg" \
	  --qd "-0.8049 -0.4430 0.0938 0.9150 0.9298"
	@echo
	@echo "== eom impact: its swing foot strikes, the stance foot lifts off, the legs swap =="
	@$(BUILD)/eom impact examples/three_link.yaml --contact foot2 --release foot1 \
	  --q "0.2955 0.9553 3.3416 2.7416 0.1" --qd "0.7643 -0.2364 0.7 -0.4 0.1" --relabel
	@echo
	@echo "== eom gait: the passive compass-gait walker's periodic gait down a 3-degree slope =="
	@$(BUILD)/eom gait examples/compass_gait.yaml
	@echo
	@echo "== eom gait: the biped walking on level ground under its HZD controller =="
	@$(BUILD)/eom gait examples/three_link_walking.yaml
	@echo
	@echo "== eom simulate: 20 steps of it, as an animation and a plot to open =="
	@$(BUILD)/eom simulate examples/three_link_walking.yaml --steps 20 --animate $(BUILD)/walk.html --plot $(BUILD)/walk.svg > $(BUILD)/walk.txt
	@sed -n '1,6p;24p' $(BUILD)/walk.txt
	@echo "   open $(BUILD)/walk.html (play, pause, time slider) and $(BUILD)/walk.svg"
	@echo
	@echo "== eom optimize: Kelly's five-link biped, the least torque for a 0.4 m step in 0.6 s (his optimum: 263.69885) =="
	@$(BUILD)/eom optimize examples/five_link_walking.yaml --write-hybrid $(BUILD)/five_link_gait.yaml --plot $(BUILD)/five_link_gait.svg
	@echo
	@echo "== eom gait: the controller it wrote walks near that gait =="
	@$(BUILD)/eom gait $(BUILD)/five_link_gait.yaml | sed -n '1p;/^period /p;/stable/p'
	@echo
	@echo "== eom optimize: RABBIT on FROST's URDF, FROST's gait problem (0.75 m/s, |u| <= 100 N m, mu = 0.6) =="
	@if [ -f ../shared/robots/rabbit.urdf ]; then \
	  $(BUILD)/eom optimize examples/rabbit_walking.yaml --write-hybrid $(BUILD)/rabbit_gait.yaml --plot $(BUILD)/rabbit_gait.svg && \
	  echo && echo "== eom gait: RABBIT walking under the HZD controller it wrote ==" && \
	  $(BUILD)/eom gait $(BUILD)/rabbit_gait.yaml | sed -n '1p;/^period /p;/stable/p;/on the orbit/p'; \
	else echo "   skipped: ../shared/robots/rabbit.urdf is absent (the robots sit next to this folder)"; fi
	@echo
	@echo "== Python: import eom (PYTHONPATH=$(BUILD)/python /usr/bin/python3), the biped's D at (i) =="
	@PYTHONPATH=$(BUILD)/python /usr/bin/python3 -c "import eom, numpy as np; m = eom.load_model('examples/three_link.yaml'); \
	  print(np.round(eom.mass_matrix(m, eom.Data(m), [0.5, np.sqrt(3)/2, np.radians(150), np.radians(120), np.radians(30)]), 4))"

# the whole suite: everything the demo builds, and the tests (not the benchmarks)
test: deps-test
	$(call configure,$(BUILD),-DCMAKE_BUILD_TYPE=Release -DEOM_BUILD_TESTS=ON -DEOM_BUILD_BENCH=OFF -DEOM_BUILD_PYTHON=ON)
	@cmake --build $(BUILD) -j $(JOBS)
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-sanitize: deps-test
# -O1 with line tables: ASan's advice; Eigen at -O0 made the suite twice as slow
# for the same compile time. Asserts stay on (no NDEBUG)
	$(call configure,$(BUILD)-sanitize,-DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DEOM_SANITIZE=ON -DEOM_BUILD_TESTS=ON -DEOM_BUILD_BENCH=OFF -DEOM_BUILD_PYTHON=OFF)
	@cmake --build $(BUILD)-sanitize -j $(JOBS)
# Reports unsymbolized first: symbolizing the stack of CLN's one leak at start-up
# (suppressed) cost every test process and every eom call 0.14 s, a third of
# the suite's time; failed tests run again with symbolized reports
	@cd $(BUILD)-sanitize && export LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp && \
	  ASAN_OPTIONS=symbolize=0 ctest -j $(JOBS) || { \
	  echo "== the failed tests again, with symbolized sanitizer reports =="; \
	  ASAN_OPTIONS=symbolize=1 ctest --rerun-failed --output-on-failure; exit 1; }

fuzz:
	@bash scripts/fuzz.sh

bench: deps-bench
	$(call configure,$(BUILD),-DCMAKE_BUILD_TYPE=Release -DEOM_BUILD_TESTS=ON -DEOM_BUILD_BENCH=ON -DEOM_BUILD_PYTHON=ON)
	@cmake --build $(BUILD) -j $(JOBS)
	@for b in $(BUILD)/bench/eom_bench_*; do $$b --benchmark_counters_tabular=true; done

clean:
	rm -rf $(BUILD)
