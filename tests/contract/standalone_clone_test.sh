#!/usr/bin/env bash
# The repository stands alone: a clone without the sibling shared/ folder configures, builds the
# tests that read real inputs (rigs, networks, drawings), and passes them. It builds into
# BUILD_DIR/standalone so ccache (CCACHE_BASEDIR = the source root, set by the Makefile)
# reuses the main build's objects.
# Usage: standalone_clone_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src="$1"; build="$2"
root="$build/standalone"
rm -rf "$root"
mkdir -p "$root"
trap 'rm -rf "$root"' EXIT
git clone --quiet --no-hardlinks "$src" "$root/repo"
if [[ -e "$root/shared" ]]; then echo "FAIL: $root/shared exists"; exit 1; fi
if grep -rIl --exclude-dir=.git --exclude-dir=node_modules -e '\.\./shared' "$root/repo" \
     --include='*.cpp' --include='*.h' --include='*.txt' --include='*.cmake' --include='*.sh' \
     --include='Makefile' --include='README.md'; then
  echo "FAIL: the files above refer to the sibling shared folder"; exit 1
fi
targets=(obj_polylines_test gltf_reader_test svg_reader_test sketched_networks_test)
cmake -S "$root/repo" -B "$root/repo/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSKETCHLIFT_BUILD_BENCH=OFF >"$root/configure.log" 2>&1 || { cat "$root/configure.log"; exit 1; }
cmake --build "$root/repo/build" -j "$(nproc)" --target "${targets[@]}" >"$root/build.log" 2>&1 \
  || { tail -50 "$root/build.log"; exit 1; }
for t in "${targets[@]}"; do
  "$root/repo/build/tests/$t" --gtest_brief=1 || { echo "FAIL: $t in the standalone clone"; exit 1; }
done
echo "standalone clone: ${#targets[@]} test programs passed without the sibling shared/ folder"
