#!/usr/bin/env bash
# The installable package, end to end (issue 14): install the build tree into a temporary prefix,
# build examples/custom-controller against it (find_package, no path into the source tree), then
# run what the README promises with the installed CLI from a folder outside the repository:
# the plugin's controller in `simulate`, a 2-seed `run` beside dlsdf, `describe`, and the
# step-API program. Also a pkg-config build of a small program. Usage: example_test.sh BUILD SRC
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/rotorlab-install-test.XXXXXX)
trap 'rm -rf "$work"' EXIT

echo "== install into $work/prefix"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in lib/cmake/rotorlab/rotorlabConfig.cmake lib/cmake/rotorlab/rotorlabConfigVersion.cmake \
         lib/pkgconfig/rotorlab.pc include/rotorlab/rotorlab.h include/rotorlab/version.h \
         bin/rotorlab share/rotorlab/scenarios/s1-paper.yaml share/rotorlab/experiments/reproduce.yaml; do
  test -e "$work/prefix/$f" || { echo "missing from the install tree: $f"; exit 1; }
done

echo "== build examples/custom-controller against it"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$src/examples/custom-controller" -B "$work/example" "${generator[@]}" \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/example" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
plugin="$work/example/librotorlab_custom_pd.so"
test -f "$plugin"

# The installed CLI, run from a folder that is not the repository: the shipped scenarios are
# embedded, and the library is found through the CLI's own RUNPATH.
cd "$work"
rl="$work/prefix/bin/rotorlab"
version=$("$rl" --version)
echo "$version"

echo "== describe controller custom_pd"
"$rl" --plugin "$plugin" describe controller custom_pd | tee describe.txt
grep -q "position_kp" describe.txt
"$rl" --plugin "$plugin" describe controller custom_pd --format json \
  | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["name"]=="custom_pd" and len(d["parameters"])>=2, d'

echo "== simulate s0-nominal --controller custom_pd"
"$rl" --plugin "$plugin" simulate s0-nominal --controller custom_pd --out sim
python3 - <<'PY'
import json
s = json.load(open("sim/summary.json"))
assert s["controller"] == "custom_pd" and s["exit_status"] == "completed", s["exit_status"]
rmse = s["metrics"]["rmse_pos_m"]
print(f"custom_pd on s0-nominal: rmse_pos_m = {rmse:.3f} m")
assert rmse < 0.5, rmse
PY

echo "== a 2-seed run with custom_pd beside dlsdf"
cat >compare.yaml <<'YAML'
name: custom-vs-dlsdf
seeds: [1, 2]
set: [horizon_s=40]
scenarios: [s1-paper]
controllers: [custom_pd, dlsdf]
YAML
"$rl" --plugin "$plugin" run compare.yaml --quiet --out compare
test "$(grep -c ',custom_pd,' compare/metrics.csv)" = 2
test "$(grep -c ',dlsdf,' compare/metrics.csv)" = 2
python3 -c 'import json; m=json.load(open("compare/manifest.json")); assert m["plugins"][0]["path"].endswith("librotorlab_custom_pd.so"), m["plugins"]'

echo "== step_hover (the step API from the user's own program)"
"$work/example/step_hover" | tee step_hover.txt
grep -q "final position error" step_hover.txt

echo "== pkg-config"
cat >version.cc <<'CC'
#include <rotorlab/version.h>
#include <cstdio>
int main() { std::printf("%s\n", rotorlab::VersionString().c_str()); return 0; }
CC
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
c++ version.cc $(pkg-config --cflags --libs rotorlab) -Wl,-rpath,"$work/prefix/lib" -o version
test "$(./version)" = "$(pkg-config --modversion rotorlab)"
echo "$version" | grep -q "rotorlab $(./version) "
echo "ok"
