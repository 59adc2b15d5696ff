#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang with ASan and UBSan) into build-fuzz/ and
# runs each for SECONDS (default 60), seeded from examples/ and tests/data/. The corpus each
# run grows is kept in build-fuzz/corpus/<target> for the next run. A finding ends that
# target's run with libFuzzer's report in build-fuzz/<target>.log and the input (crash-*,
# leak-*, timeout-*, oom-*) in build-fuzz/findings/<target>/; the script then exits 1.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 600 fuzz_ltlmop
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}; shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_ltlmop fuzz_structuredslugs fuzz_slugsin fuzz_spectra fuzz_pipeline)
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGR1X_FUZZ=ON \
  -DGR1X_BUILD_TESTS=OFF -DGR1X_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]}"

# Seeds: the project's own files, the .spec ones joined with their region file.
seed() {  # seed TARGET FILE...
  local dir=build-fuzz/seeds/$1; shift
  mkdir -p "$dir"
  for f in "$@"; do cp "$f" "$dir/$(echo "$f" | tr '/' '_')"; done
}
mapfile -t structured < <(find examples tests/data -name '*.structuredslugs' -size -4k)
mapfile -t prefix < <(find examples tests/data -name '*.slugsin' -size -16k)
seed fuzz_structuredslugs "${structured[@]}"
seed fuzz_pipeline "${structured[@]}"
seed fuzz_slugsin "${prefix[@]}"
mapfile -t spectra < <(find examples tests/data -name '*.spectra' -size -16k)
seed fuzz_spectra "${spectra[@]}"
mkdir -p build-fuzz/seeds/fuzz_ltlmop
while IFS= read -r spec; do
  regions=$(awk '/^RegionFile:/ { getline; gsub(/^[ \t]+|[ \t\r]+$/, ""); print; exit }' "$spec")
  out=build-fuzz/seeds/fuzz_ltlmop/$(echo "$spec" | tr '/' '_')
  cat "$spec" > "$out"
  if [ -n "$regions" ] && [ -f "$(dirname "$spec")/$regions" ]; then
    printf '\n%%%%REGIONS%%%%\n' >> "$out"
    cat "$(dirname "$spec")/$regions" >> "$out"
  fi
done < <(find examples tests/data -name '*.spec')

status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  log=build-fuzz/$t.log
  echo "fuzz: $t for ${seconds}s (log: $log)" >&2
  if ! (cd "build-fuzz/findings/$t" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "../../tests/fuzz/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -print_final_stats=1 \
        "../../corpus/$t" "../../seeds/$t") >"$log" 2>&1; then
    echo "fuzz: $t FOUND A PROBLEM; the input is in build-fuzz/findings/$t/:" >&2
    grep -E 'ERROR|SUMMARY|deadly|Test unit written' "$log" >&2 || tail -n 30 "$log" >&2
    status=1
  fi
  grep -E '^stat::number_of_executed_units|^Done' "$log" >&2 || true
done
exit $status
